//! A system of FMU instances and Rust blocks (the terrain), wired by connections and driven
//! by input signals: the part common to the Model Exchange and the Co-Simulation masters.
//!
//! Connections are propagated in an order that respects the output dependencies of each
//! FMU's `<ModelStructure>` (a block's outputs depend on all its inputs): a value is read
//! only after every input it depends on was set. A cycle is an algebraic loop and refused.
use super::description::VarType;
use super::instance::{CallError, Instance};
use super::signal::{Signal, SineBank};

/// A component written in Rust: algebraic, its outputs a function of time and inputs.
pub trait Block {
    fn inputs(&self) -> &[&'static str];
    fn outputs(&self) -> &[&'static str];
    fn eval(&mut self, t: f64, u: &[f64], y: &mut [f64]);
}

/// Where a value lives: variable `var` of node `node` (a value reference for an FMU, an
/// index into the block's inputs or outputs for a block).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Port {
    pub node: usize,
    pub var: u32,
}

/// A variable of a system, resolved ([`System::probe`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Probe {
    Fmu { node: usize, vr: u32, ty: VarType },
    Block(Port),
}

pub enum Node<'a> {
    Fmu(Instance<'a>),
    Block {
        name: String,
        block: Box<dyn Block + 'a>,
        u: Vec<f64>,
        y: Vec<f64>,
        dirty: bool,
    },
}

impl Node<'_> {
    pub fn name(&self) -> &str {
        match self {
            Node::Fmu(i) => &i.name,
            Node::Block { name, .. } => name,
        }
    }
}

/// Signals driving the inputs of one FMU.
struct Driven {
    node: usize,
    vrs: Vec<u32>,
    signals: Vec<Signal>,
    /// Where each signal's sinusoids are in the system's [`SineBank`].
    sine_index: Vec<Vec<usize>>,
    values: Vec<f64>,
    /// The values the FMU last accepted from [`System::apply_signals`], valid while
    /// `in_sync`. An FMU keeps its inputs' values until they are set again, so unchanged
    /// values (constant inputs, most of all) are not set again at every evaluation.
    sent: Vec<f64>,
    in_sync: bool,
    /// Every signal of this FMU is constant: once in sync, nothing is computed again.
    constant: bool,
}

/// Why an evaluation failed: a refused point (fmi2Discard) or anything else.
#[derive(Debug, Clone)]
pub enum Failure {
    Discard(String),
    Fatal(String),
}

impl From<CallError> for Failure {
    fn from(e: CallError) -> Failure {
        if e.is_discard() {
            Failure::Discard(e.to_string())
        } else {
            Failure::Fatal(e.to_string())
        }
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::Discard(m) | Failure::Fatal(m) => f.write_str(m),
        }
    }
}

pub struct System<'a> {
    pub nodes: Vec<Node<'a>>,
    /// (from, to), in propagation order.
    links: Vec<(Port, Port)>,
    driven: Vec<Driven>,
    sines: SineBank,
    /// Some of `nodes` is a block.
    has_blocks: bool,
}

impl<'a> System<'a> {
    pub fn new() -> System<'a> {
        System {
            nodes: Vec::new(),
            links: Vec::new(),
            driven: Vec::new(),
            sines: SineBank::default(),
            has_blocks: false,
        }
    }

    pub fn add_fmu(&mut self, inst: Instance<'a>) -> usize {
        self.nodes.push(Node::Fmu(inst));
        self.nodes.len() - 1
    }

    pub fn add_block(&mut self, name: &str, block: Box<dyn Block + 'a>) -> usize {
        let (nu, ny) = (block.inputs().len(), block.outputs().len());
        self.has_blocks = true;
        self.nodes.push(Node::Block {
            name: name.into(),
            block,
            u: vec![0.0; nu],
            y: vec![0.0; ny],
            dirty: true,
        });
        self.nodes.len() - 1
    }

    /// The index of the node called `name`.
    pub fn node(&self, name: &str) -> Result<usize, String> {
        self.nodes
            .iter()
            .position(|n| n.name() == name)
            .ok_or_else(|| format!("the system has no component {name:?}"))
    }

    pub fn fmu(&self, node: usize) -> Option<&Instance<'a>> {
        match self.nodes.get(node) {
            Some(Node::Fmu(i)) => Some(i),
            _ => None,
        }
    }

    pub fn fmus(&self) -> impl Iterator<Item = &Instance<'a>> {
        self.nodes.iter().filter_map(|n| match n {
            Node::Fmu(i) => Some(i),
            _ => None,
        })
    }

    /// The port of `component.variable`; `output` says which side a block's name is on.
    pub fn port(&self, path: &str, output: bool) -> Result<Port, String> {
        let (c, v) = path
            .split_once('.')
            .ok_or_else(|| format!("{path:?} is not component.variable"))?;
        let node = self.node(c)?;
        let var = match &self.nodes[node] {
            Node::Fmu(i) => {
                let var = i.md.variable(v)?;
                let want = if output { "output" } else { "input" };
                if var.var_type != VarType::Real {
                    return Err(format!(
                        "{path} is {:?}; connections carry Reals",
                        var.var_type
                    ));
                }
                if output && !matches!(var.causality.as_str(), "output" | "local")
                    || !output && var.causality != "input" && var.causality != "parameter"
                {
                    return Err(format!("{path} is {}, not an {want}", var.causality));
                }
                var.vr
            }
            Node::Block { block, .. } => {
                let names = if output {
                    block.outputs()
                } else {
                    block.inputs()
                };
                names.iter().position(|n| *n == v).ok_or_else(|| {
                    format!(
                        "{c} has no {} {v:?}",
                        if output { "output" } else { "input" }
                    )
                })? as u32
            }
        };
        Ok(Port { node, var })
    }

    /// Drive `component.input` with a signal.
    pub fn drive(&mut self, path: &str, signal: Signal) -> Result<(), String> {
        let p = self.port(path, false)?;
        if !matches!(self.nodes[p.node], Node::Fmu(_)) {
            return Err(format!("{path}: signals drive FMU inputs"));
        }
        if self.links.iter().any(|l| l.1 == p)
            || self
                .driven
                .iter()
                .any(|d| d.node == p.node && d.vrs.contains(&p.var))
        {
            return Err(format!("{path} is driven twice"));
        }
        let index = self.sines.register(&signal);
        let signal_constant = signal.is_constant();
        match self.driven.iter_mut().find(|d| d.node == p.node) {
            Some(d) => {
                d.vrs.push(p.var);
                d.signals.push(signal);
                d.sine_index.push(index);
                d.values.push(0.0);
                d.constant &= signal_constant;
                // The new input has not been set yet.
                d.in_sync = false;
            }
            None => self.driven.push(Driven {
                node: p.node,
                vrs: vec![p.var],
                signals: vec![signal],
                sine_index: vec![index],
                values: vec![0.0],
                sent: Vec::new(),
                in_sync: false,
                constant: signal_constant,
            }),
        }
        Ok(())
    }

    /// Connect an output to an input (call [`System::order`] after the last one).
    pub fn connect(&mut self, from: &str, to: &str) -> Result<(), String> {
        let a = self.port(from, true)?;
        let b = self.port(to, false)?;
        if self.links.iter().any(|l| l.1 == b)
            || self
                .driven
                .iter()
                .any(|d| d.node == b.node && d.vrs.contains(&b.var))
        {
            return Err(format!("{to} is driven twice"));
        }
        self.links.push((a, b));
        Ok(())
    }

    /// Whether output `from` depends on input `to` of the same node.
    fn depends(&self, from: Port, to: Port) -> bool {
        if from.node != to.node {
            return false;
        }
        match &self.nodes[from.node] {
            Node::Block { .. } => true,
            Node::Fmu(i) => {
                let md = i.md;
                let out = md
                    .variables
                    .iter()
                    .position(|v| v.vr == from.var && v.var_type == VarType::Real);
                let inp = md.variables.iter().position(|v| {
                    v.vr == to.var && v.var_type == VarType::Real && v.causality == "input"
                });
                match (out, inp) {
                    (Some(o), Some(k)) => {
                        // A state is known before any input is set.
                        if md.states().contains(&o) {
                            false
                        } else {
                            md.input_dependencies(o).contains(&k)
                        }
                    }
                    _ => false,
                }
            }
        }
    }

    /// Sort the connections so that each is propagated after those it depends on.
    pub fn order(&mut self) -> Result<(), String> {
        let n = self.links.len();
        // before[j]: links that must come before link j.
        let before: Vec<Vec<usize>> = (0..n)
            .map(|j| {
                (0..n)
                    .filter(|&i| self.depends(self.links[j].0, self.links[i].1))
                    .collect()
            })
            .collect();
        let mut done = vec![false; n];
        let mut order = Vec::with_capacity(n);
        while order.len() < n {
            let next = (0..n).find(|&j| !done[j] && before[j].iter().all(|&i| done[i]));
            match next {
                Some(j) => {
                    done[j] = true;
                    order.push(self.links[j]);
                }
                None => {
                    let stuck: Vec<String> = (0..n)
                        .filter(|&j| !done[j])
                        .map(|j| self.describe(self.links[j].0, true))
                        .collect();
                    return Err(format!(
                        "algebraic loop through {}: this master does not solve loops",
                        stuck.join(", ")
                    ));
                }
            }
        }
        self.links = order;
        Ok(())
    }

    fn describe(&self, p: Port, output: bool) -> String {
        match &self.nodes[p.node] {
            Node::Fmu(i) => {
                let name =
                    i.md.variables
                        .iter()
                        .find(|v| v.vr == p.var && v.var_type == VarType::Real)
                        .map_or("?", |v| v.name.as_str());
                format!("{}.{name}", i.name)
            }
            Node::Block { name, block, .. } => {
                let names = if output {
                    block.outputs()
                } else {
                    block.inputs()
                };
                format!("{name}.{}", names.get(p.var as usize).unwrap_or(&"?"))
            }
        }
    }

    /// Set every signal-driven input at time t.
    #[inline]
    pub fn apply_signals(&mut self, t: f64) -> Result<(), Failure> {
        if self.driven.iter().all(|d| d.constant && d.in_sync) {
            return Ok(());
        }
        self.apply_changing_signals(t)
    }

    /// [`System::apply_signals`] when some signal may have changed.
    #[inline(never)]
    fn apply_changing_signals(&mut self, t: f64) -> Result<(), Failure> {
        let sines = self.sines.at(t);
        for d in &mut self.driven {
            for ((v, s), index) in d.values.iter_mut().zip(&d.signals).zip(&d.sine_index) {
                *v = s.value_from(t, sines, index);
            }
        }
        for k in 0..self.driven.len() {
            let d = &mut self.driven[k];
            let same = d
                .sent
                .iter()
                .zip(&d.values)
                .all(|(p, q)| p.to_bits() == q.to_bits());
            if d.in_sync && same {
                continue;
            }
            d.in_sync = false;
            let d = &self.driven[k];
            if let Node::Fmu(i) = &self.nodes[d.node] {
                if let Err(e) = i.set_real(&d.vrs, &d.values) {
                    let what: Vec<String> = d
                        .vrs
                        .iter()
                        .zip(&d.values)
                        .map(|(&var, v)| {
                            format!("{} = {v}", self.describe(Port { node: d.node, var }, false))
                        })
                        .collect();
                    let f = Failure::from(e);
                    let m = format!("setting {} at t = {t}: {f}", what.join(", "));
                    return Err(match f {
                        Failure::Discard(_) => Failure::Discard(m),
                        Failure::Fatal(_) => Failure::Fatal(m),
                    });
                }
            }
            let d = &mut self.driven[k];
            d.sent.clear();
            d.sent.extend_from_slice(&d.values);
            d.in_sync = true;
        }
        Ok(())
    }

    /// Give each signal-driven input of a Co-Simulation FMU its slope at t (first-order
    /// input derivatives), where the FMU can interpolate inputs.
    pub fn apply_signal_slopes(&mut self, t: f64) -> Result<(), Failure> {
        for d in &mut self.driven {
            if let Node::Fmu(i) = &self.nodes[d.node] {
                if !i.can_interpolate_inputs() {
                    continue;
                }
                for (v, s) in d.values.iter_mut().zip(&d.signals) {
                    *v = s.slope(t);
                }
                // A ramped input is set again at the next communication point even if its
                // value comes back bit for bit.
                if d.values.iter().any(|&v| v != 0.0) {
                    d.in_sync = false;
                }
                i.set_input_slopes(&d.vrs, &d.values)?;
            }
        }
        Ok(())
    }

    /// The instants where some signal has a corner or a jump, sorted, in (t0, t1].
    pub fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        let mut b: Vec<f64> = self
            .driven
            .iter()
            .flat_map(|d| d.signals.iter().flat_map(|s| s.breakpoints()))
            .filter(|&t| t > t0 && t <= t1)
            .collect();
        b.sort_by(f64::total_cmp);
        b.dedup();
        b
    }

    fn read(&mut self, t: f64, p: Port) -> Result<f64, Failure> {
        match &mut self.nodes[p.node] {
            Node::Fmu(i) => {
                let mut v = [0.0];
                i.get_real(&[p.var], &mut v)?;
                Ok(v[0])
            }
            Node::Block {
                block, u, y, dirty, ..
            } => {
                if *dirty {
                    block.eval(t, u, y);
                    *dirty = false;
                }
                Ok(y[p.var as usize])
            }
        }
    }

    /// Copy every connection's value, in order, at time t.
    #[inline]
    pub fn propagate(&mut self, t: f64) -> Result<(), Failure> {
        if self.links.is_empty() && !self.has_blocks {
            // One FMU alone (the common run): nothing to copy, no block to refresh.
            return Ok(());
        }
        self.propagate_links(t)
    }

    /// [`System::propagate`] for a system with connections or blocks.
    #[inline(never)]
    fn propagate_links(&mut self, t: f64) -> Result<(), Failure> {
        for node in &mut self.nodes {
            if let Node::Block { dirty, .. } = node {
                *dirty = true;
            }
        }
        for k in 0..self.links.len() {
            let (from, to) = self.links[k];
            let v = self.read(t, from)?;
            if !v.is_finite() {
                return Err(Failure::Fatal(format!(
                    "{} = {v} at t = {t}",
                    self.describe(from, true)
                )));
            }
            match &mut self.nodes[to.node] {
                Node::Fmu(i) => i.set_real(&[to.var], &[v])?,
                Node::Block { u, dirty, .. } => {
                    u[to.var as usize] = v;
                    *dirty = true;
                }
            }
        }
        Ok(())
    }

    /// The value of `component.variable` (an FMU variable as a number, or a block output).
    pub fn value(&mut self, t: f64, path: &str) -> Result<f64, String> {
        let p = self.probe(path)?;
        self.read_probe(t, p)
    }

    /// `component.variable` resolved once, for reading it again and again.
    pub fn probe(&self, path: &str) -> Result<Probe, String> {
        let (c, v) = path
            .split_once('.')
            .ok_or_else(|| format!("{path:?} is not component.variable"))?;
        let node = self.node(c)?;
        match &self.nodes[node] {
            Node::Fmu(i) => {
                let var = i.md.variable(v)?;
                if var.var_type == VarType::String {
                    return Err(format!("{path} is a String"));
                }
                Ok(Probe::Fmu {
                    node,
                    vr: var.vr,
                    ty: var.var_type,
                })
            }
            Node::Block { .. } => Ok(Probe::Block(self.port(path, true)?)),
        }
    }

    /// The value of a [`System::probe`] at the current point (time t for blocks).
    pub fn read_probe(&mut self, t: f64, p: Probe) -> Result<f64, String> {
        match p {
            Probe::Fmu { node, vr, ty } => match &self.nodes[node] {
                Node::Fmu(i) => i.get_number_of(vr, ty).map_err(|e| e.to_string()),
                Node::Block { .. } => unreachable!("a probe of an FMU"),
            },
            Probe::Block(port) => self.read(t, port).map_err(|e| e.to_string()),
        }
    }
}

impl Default for System<'_> {
    fn default() -> Self {
        System::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A block whose output is the time.
    struct Clock;

    impl Block for Clock {
        fn inputs(&self) -> &[&'static str] {
            &[]
        }
        fn outputs(&self) -> &[&'static str] {
            &["t"]
        }
        fn eval(&mut self, t: f64, _u: &[f64], y: &mut [f64]) {
            y[0] = t;
        }
    }

    /// A block is evaluated again at every new point, even in a system without
    /// connections (the pass over the connections is skipped only when there is no block).
    #[test]
    fn a_block_without_connections_follows_the_time() {
        let mut sys = System::new();
        sys.add_block("clock", Box::new(Clock));
        for t in [1.0, 2.0, 3.5] {
            sys.propagate(t).unwrap();
            assert_eq!(sys.value(t, "clock.t").unwrap(), t);
        }
    }
}
