//! FMU states (fmi2GetFMUstate & co.) and their serialized form, for any model.
//!
//! Layout (little endian):
//! `magic "RSFMI2ST"` | `version u32` | `total size u64` | `GUID` | `interface u8` | `mode u32` |
//! `time f64` | `tolerance flag u8, f64` | `stop-time flag u8, f64` | `x: nx f64` |
//! `u: nu f64` | `du: nu f64` | `disc: nd f64` | the Co-Simulation solver: `last successful
//! time f64`, `terminated u8`, `continuation u8`, `t_int f64`, `x_int: nx f64`, `h f64`,
//! `t_old f64`, `h_old f64`, `method u8` (0 Dormand–Prince 5(4), 1 DOP853), `dense output:
//! 5 nx (5(4)) or 8 nx (DOP853) f64`, `derivative flag u8`, `nx f64` |
//! the event indicators' memory: `valid u8`, `z_prev: nz f64`, `pending stop flag u8, time f64,
//! message length u32, message (UTF-8, at most 4096 bytes)` | the layer's bookkeeping:
//! `warned: nz u8`, `warned past stopTime u8`, `holds in a row: nu u32`, `inputs held u64` |
//! `number of integer parameters u32` | `i32 ...` | `number of real parameters u32` |
//! `f64 ...` | `FNV-1a 32-bit checksum of everything before it`.
//! The FMI 3.0 layer writes the same layout with magic `RSFMI3ST` and its instantiationToken
//! in place of the GUID ([`Blob`]). A blob with another magic (the other layer's, for one),
//! version, size, GUID or checksum is refused, and so is one whose values the FMU would
//! refuse through fmi2SetReal.
//! Version 4 added the method byte (version 3 had no DOP853), version 5 the indicators' memory
//! and the bookkeeping (a restored run reports the same lift-offs and holds).
use super::cosim::CsSnapshot;
use super::instance::Interface;
use super::state::ModelState;
use super::watch::WatchMemory;
use crate::fmu::{Access, FmuModel, MAX_CONSECUTIVE_HOLDS};
use crate::integrate::{Method, Snapshot};

const VERSION: u32 = 5;

/// The longest message of a pending stop a blob may carry [bytes].
const MAX_MESSAGE: usize = 4096;

/// What the FMI layer keeps about a run besides its values: which event indicators have
/// reported, whether SetTime past the stopTime was reported, and the held inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Bookkeeping {
    pub warned: Vec<bool>,
    pub warned_past_stop: bool,
    pub holds: Vec<u32>,
    pub inputs_held: u64,
}

/// Which FMI layer a blob belongs to: the magic, and the model's identity in the header
/// (the FMI 2.0 GUID or the FMI 3.0 instantiationToken). A blob of one layer is refused by
/// the other, naming the version it came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Blob {
    Fmi2,
    Fmi3,
}

impl Blob {
    const ALL: [Blob; 2] = [Blob::Fmi2, Blob::Fmi3];

    pub fn magic(self) -> &'static [u8; 8] {
        match self {
            Blob::Fmi2 => b"RSFMI2ST",
            Blob::Fmi3 => b"RSFMI3ST",
        }
    }

    pub fn version_name(self) -> &'static str {
        match self {
            Blob::Fmi2 => "FMI 2.0",
            Blob::Fmi3 => "FMI 3.0",
        }
    }

    /// What identifies the model in the header.
    fn identity<M: FmuModel>(self) -> &'static str {
        match self {
            Blob::Fmi2 => M::info().guid,
            Blob::Fmi3 => M::info().token,
        }
    }

    fn identity_name(self) -> &'static str {
        match self {
            Blob::Fmi2 => "GUID",
            Blob::Fmi3 => "instantiationToken",
        }
    }
}

/// Everything that defines the trajectory of an instance from now on.
#[derive(Clone)]
pub struct FmuState<M: FmuModel> {
    pub mode: ModelState,
    pub interface: Interface,
    pub time: f64,
    pub tolerance: Option<f64>,
    pub stop_time: Option<f64>,
    pub x: Vec<f64>,
    pub u: Vec<f64>,
    pub du: Vec<f64>,
    pub disc: Vec<f64>,
    pub params: M::Params,
    /// `None` when a parameter changed after the last build.
    pub model: Option<M>,
    pub book: Bookkeeping,
    /// The Co-Simulation solver, so that a restored step repeats bit for bit.
    pub cs: CsSnapshot,
}

fn fnv1a_32(bytes: &[u8]) -> u32 {
    let mut h: u32 = 0x811c_9dc5;
    for &b in bytes {
        h ^= b as u32;
        h = h.wrapping_mul(0x0100_0193);
    }
    h
}

fn put_opt(out: &mut Vec<u8>, v: Option<f64>) {
    out.push(v.is_some() as u8);
    out.extend_from_slice(&v.unwrap_or(0.0).to_le_bytes());
}

fn put_all(out: &mut Vec<u8>, v: &[f64]) {
    for x in v {
        out.extend_from_slice(&x.to_le_bytes());
    }
}

fn real_params<M: FmuModel>() -> impl Iterator<Item = &'static crate::fmu::Variable<M>> {
    M::info()
        .variables
        .iter()
        .filter(|v| matches!(v.access, Access::Param { .. }))
}

fn integer_params<M: FmuModel>() -> impl Iterator<Item = &'static crate::fmu::Variable<M>> {
    M::info()
        .variables
        .iter()
        .filter(|v| matches!(v.access, Access::Integer { .. }))
}

impl<M: FmuModel> FmuState<M> {
    /// The serialized bytes (FMI 2.0).
    pub fn serialize(&self) -> Vec<u8> {
        self.serialize_as(Blob::Fmi2)
    }

    /// The serialized bytes for one FMI layer.
    pub fn serialize_as(&self, kind: Blob) -> Vec<u8> {
        let guid = kind.identity::<M>();
        let mut out = Vec::with_capacity(self.serialized_size_as(kind));
        out.extend_from_slice(kind.magic());
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&0u64.to_le_bytes()); // size, patched below
        out.extend_from_slice(guid.as_bytes());
        out.push(match self.interface {
            Interface::ModelExchange => 0,
            Interface::CoSimulation => 1,
        });
        out.extend_from_slice(&self.mode.0.to_le_bytes());
        out.extend_from_slice(&self.time.to_le_bytes());
        put_opt(&mut out, self.tolerance);
        put_opt(&mut out, self.stop_time);
        put_all(&mut out, &self.x);
        put_all(&mut out, &self.u);
        put_all(&mut out, &self.du);
        put_all(&mut out, &self.disc);
        let cs = &self.cs;
        out.extend_from_slice(&cs.last_successful_time.to_le_bytes());
        out.push(cs.terminated as u8);
        out.push(cs.continuation as u8);
        out.extend_from_slice(&cs.t_int.to_le_bytes());
        put_all(&mut out, &cs.x_int);
        put_all(&mut out, &[cs.solver.h, cs.solver.t_old, cs.solver.h_old]);
        out.push(method_code(cs.solver.method));
        put_all(&mut out, &cs.solver.rcont);
        out.push(cs.solver.fsal.is_some() as u8);
        put_all(
            &mut out,
            cs.solver
                .fsal
                .as_deref()
                .unwrap_or(&vec![0.0; self.x.len()]),
        );
        let w = &cs.watch;
        out.push(w.valid as u8);
        put_all(&mut out, &w.z_prev);
        match &w.pending_stop {
            Some((t, m)) => {
                let m = pending_text(m);
                out.push(1);
                out.extend_from_slice(&t.to_le_bytes());
                out.extend_from_slice(&(m.len() as u32).to_le_bytes());
                out.extend_from_slice(m.as_bytes());
            }
            None => {
                out.push(0);
                out.extend_from_slice(&0f64.to_le_bytes());
                out.extend_from_slice(&0u32.to_le_bytes());
            }
        }
        let b = &self.book;
        out.extend(b.warned.iter().map(|&w| w as u8));
        out.push(b.warned_past_stop as u8);
        for n in &b.holds {
            out.extend_from_slice(&n.to_le_bytes());
        }
        out.extend_from_slice(&b.inputs_held.to_le_bytes());
        out.extend_from_slice(&(integer_params::<M>().count() as u32).to_le_bytes());
        for v in integer_params::<M>() {
            if let Access::Integer { get, .. } = v.access {
                out.extend_from_slice(&get(&self.params).to_le_bytes());
            }
        }
        out.extend_from_slice(&(real_params::<M>().count() as u32).to_le_bytes());
        for v in real_params::<M>() {
            if let Access::Param { get, .. } = v.access {
                out.extend_from_slice(&get(&self.params).to_le_bytes());
            }
        }
        let size = (out.len() + 4) as u64;
        out[12..20].copy_from_slice(&size.to_le_bytes());
        let sum = fnv1a_32(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    pub fn serialized_size(&self) -> usize {
        self.serialized_size_as(Blob::Fmi2)
    }

    pub fn serialized_size_as(&self, kind: Blob) -> usize {
        let info = M::info();
        let nz = info.event_indicators.len();
        8 + 4
            + 8
            + kind.identity::<M>().len()
            + 1
            + 4
            + 8
            + 9
            + 9
            + 8 * (info.nx + 2 * info.nu + info.nd)
            + 8
            + 2
            + 8 * (1 + info.nx + 3)
            + 1
            + 8 * self.cs.solver.method.dense_terms() * info.nx
            + 1
            + 8 * info.nx
            + 1
            + 8 * nz
            + 1
            + 8
            + 4
            + self
                .cs
                .watch
                .pending_stop
                .as_ref()
                .map_or(0, |(_, m)| pending_text(m).len())
            + nz
            + 1
            + 4 * info.nu
            + 8
            + 4
            + 4 * integer_params::<M>().count()
            + 4
            + 8 * real_params::<M>().count()
            + 4
    }

    /// Parse and validate a blob: header, checksum, every value as fmi2SetReal would check
    /// it, and the parameters through the model's own validation.
    pub fn deserialize(bytes: &[u8]) -> Result<FmuState<M>, String> {
        Self::deserialize_as(bytes, Blob::Fmi2)
    }

    /// [`FmuState::deserialize`] for one FMI layer.
    pub fn deserialize_as(bytes: &[u8], kind: Blob) -> Result<FmuState<M>, String> {
        let info = M::info();
        let mut r = Reader { bytes, pos: 0 };
        let magic = r.take(8)?;
        if magic != kind.magic() {
            if let Some(other) = Blob::ALL.iter().find(|b| b.magic()[..] == *magic) {
                return Err(format!(
                    "this is a serialized {} FMU state; an {} FMU cannot restore it",
                    other.version_name(),
                    kind.version_name()
                ));
            }
            return Err(format!(
                "not a serialized {} FMU state of this project (wrong magic)",
                kind.version_name()
            ));
        }
        let version = r.u32()?;
        if version != VERSION {
            return Err(format!(
                "serialized FMU state version {version} is not supported (this FMU reads \
                 version {VERSION}; version 3 and older, without the solver's method, come \
                 from an older build)"
            ));
        }
        let size = r.u64()?;
        if size != bytes.len() as u64 {
            return Err(format!(
                "serialized FMU state says {size} bytes but {} were given",
                bytes.len()
            ));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 4);
        let sum = u32::from_le_bytes(sum.try_into().expect("4 bytes"));
        if fnv1a_32(body) != sum {
            return Err("serialized FMU state is corrupted (checksum mismatch)".into());
        }
        let identity = kind.identity::<M>();
        if r.take(identity.len())? != identity.as_bytes() {
            return Err(format!(
                "serialized FMU state belongs to another model ({} mismatch; this is {})",
                kind.identity_name(),
                info.identifier
            ));
        }
        let interface = match r.take(1)?[0] {
            0 => Interface::ModelExchange,
            1 => Interface::CoSimulation,
            k => return Err(format!("serialized FMU state has an invalid interface {k}")),
        };
        let mode_bits = r.u32()?;
        let mode = ModelState::from_bits(mode_bits)
            .filter(|m| mode_fits(*m, interface))
            .ok_or_else(|| format!("serialized FMU state has an invalid mode {mode_bits}"))?;
        let time = r.f64()?;
        let tolerance = r.opt()?;
        let stop_time = r.opt()?;
        let x = r.vec(info.nx)?;
        let u = r.vec(info.nu)?;
        let du = r.vec(info.nu)?;
        let disc = r.vec(info.nd)?;
        let last_successful_time = r.f64()?;
        let terminated = r.flag()?;
        let continuation = r.flag()?;
        let t_int = r.f64()?;
        let x_int = r.vec(info.nx)?;
        let (h_next, t_old, h_old) = (r.f64()?, r.f64()?, r.f64()?);
        let method = match r.take(1)?[0] {
            0 => Method::Dopri5,
            1 => Method::Dop853,
            k => {
                return Err(format!(
                    "serialized FMU state has an invalid solver method {k}"
                ))
            }
        };
        let rcont = r.vec(method.dense_terms() * info.nx)?;
        let has_fsal = r.flag()?;
        let k0 = r.vec(info.nx)?;
        let nz = info.event_indicators.len();
        let watch_valid = r.flag()?;
        let z_prev = r.vec(nz)?;
        let has_pending = r.flag()?;
        let t_pending = r.f64()?;
        let n_message = r.u32()? as usize;
        if n_message > MAX_MESSAGE || (!has_pending && n_message > 0) {
            return Err(format!(
                "serialized FMU state has an invalid message length {n_message}"
            ));
        }
        let message = std::str::from_utf8(r.take(n_message)?)
            .map_err(|_| "serialized FMU state has a message that is not UTF-8".to_string())?
            .to_owned();
        if has_pending && !t_pending.is_finite() {
            return Err(format!(
                "serialized FMU state has an invalid pending stop time {t_pending}"
            ));
        }
        let pending_stop = has_pending.then_some((t_pending, message));
        let warned = (0..nz).map(|_| r.flag()).collect::<Result<Vec<_>, _>>()?;
        let warned_past_stop = r.flag()?;
        let holds = (0..info.nu)
            .map(|_| r.u32())
            .collect::<Result<Vec<_>, _>>()?;
        if let Some(n) = holds.iter().find(|&&n| n > MAX_CONSECUTIVE_HOLDS) {
            return Err(format!(
                "serialized FMU state has {n} holds of an input in a row (at most \
                 {MAX_CONSECUTIVE_HOLDS})"
            ));
        }
        let inputs_held = r.u64()?;
        let mut params = M::Params::default();
        let ni = r.u32()? as usize;
        if ni != integer_params::<M>().count() {
            return Err(format!(
                "serialized FMU state has {ni} integer parameters, this model has {}",
                integer_params::<M>().count()
            ));
        }
        for v in integer_params::<M>() {
            let value = r.u32()? as i32;
            if let Access::Integer { set, .. } = v.access {
                set(&mut params, value).map_err(|why| {
                    format!("serialized FMU state: {} = {value:?}: {why}", v.name)
                })?;
            }
        }
        let nr = r.u32()? as usize;
        if nr != real_params::<M>().count() {
            return Err(format!(
                "serialized FMU state has {nr} real parameters, this model has {}",
                real_params::<M>().count()
            ));
        }
        for v in real_params::<M>() {
            let value = r.f64()?;
            if !value.is_finite() || !v.in_bounds(value) {
                return Err(format!(
                    "serialized FMU state: parameter {} = {value:?} is not valid",
                    v.name
                ));
            }
            if let Access::Param { set, .. } = v.access {
                set(&mut params, value);
            }
        }
        if r.pos != body.len() {
            return Err("serialized FMU state has trailing bytes".into());
        }
        check_times(time, tolerance, stop_time, h_next, last_successful_time)?;
        if let Some(i) = x
            .iter()
            .chain(&du)
            .chain(&disc)
            .chain(&z_prev)
            .position(|v| !v.is_finite())
        {
            return Err(format!(
                "serialized FMU state holds a non-finite value (number {i} of x, du, disc, \
                 event indicators)"
            ));
        }
        for v in info.variables {
            if let Access::Input(i) = v.access {
                if let Some(why) = super::inputs::value_problem(v, u[i]) {
                    return Err(format!("serialized FMU state: {why}"));
                }
            }
        }
        M::check_inputs(&u).map_err(|e| format!("serialized FMU state: {e}"))?;
        let model = M::build(&params).map_err(|e| format!("serialized FMU state: {e}"))?;
        model
            .check_discrete(&disc)
            .map_err(|e| format!("serialized FMU state: {e}"))?;
        Ok(FmuState {
            mode,
            interface,
            time,
            tolerance,
            stop_time,
            x,
            u,
            du,
            disc,
            params,
            model: Some(model),
            cs: CsSnapshot {
                solver: Snapshot {
                    method,
                    h: h_next,
                    t_old,
                    h_old,
                    rcont,
                    fsal: has_fsal.then_some(k0),
                },
                continuation,
                t_int,
                x_int,
                last_successful_time,
                terminated,
                watch: WatchMemory {
                    valid: watch_valid,
                    z_prev,
                    pending_stop,
                },
            },
            book: Bookkeeping {
                warned,
                warned_past_stop,
                holds,
                inputs_held,
            },
        })
    }
}

/// A pending stop's message as a blob carries it: at most [`MAX_MESSAGE`] bytes, cut at a
/// character boundary.
fn pending_text(m: &str) -> &str {
    let mut end = m.len().min(MAX_MESSAGE);
    while !m.is_char_boundary(end) {
        end -= 1;
    }
    &m[..end]
}

fn method_code(m: Method) -> u8 {
    match m {
        Method::Dopri5 => 0,
        Method::Dop853 => 1,
    }
}

fn mode_fits(m: ModelState, interface: Interface) -> bool {
    let me_only = [ModelState::EVENT_MODE, ModelState::CONTINUOUS_TIME_MODE];
    let cs_only = [ModelState::STEP_COMPLETE, ModelState::STEP_FAILED];
    match interface {
        Interface::ModelExchange => !cs_only.contains(&m),
        Interface::CoSimulation => !me_only.contains(&m),
    }
}

/// The time values of a blob as fmi2SetupExperiment and fmi2DoStep would accept them.
fn check_times(
    time: f64,
    tolerance: Option<f64>,
    stop_time: Option<f64>,
    h_next: f64,
    last_successful_time: f64,
) -> Result<(), String> {
    let bad = |what: &str, v: f64| Err(format!("serialized FMU state has an invalid {what} {v:?}"));
    if !time.is_finite() {
        return bad("time", time);
    }
    if let Some(t) = tolerance {
        if !(t.is_finite() && t > 0.0 && t < 1.0) {
            return bad("tolerance", t);
        }
    }
    if let Some(s) = stop_time {
        if !s.is_finite() || s < time - 1e-9 * time.abs().max(1.0) {
            return bad("stopTime", s);
        }
    }
    if !(h_next.is_finite() && h_next > 0.0) {
        return bad("solver step", h_next);
    }
    if !last_successful_time.is_finite() {
        return bad("last successful time", last_successful_time);
    }
    Ok(())
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.bytes.len());
        match end {
            Some(e) => {
                let s = &self.bytes[self.pos..e];
                self.pos = e;
                Ok(s)
            }
            None => Err("serialized FMU state is truncated".into()),
        }
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn vec(&mut self, n: usize) -> Result<Vec<f64>, String> {
        (0..n).map(|_| self.f64()).collect()
    }
    fn flag(&mut self) -> Result<bool, String> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err("serialized FMU state has an invalid flag".into()),
        }
    }
    fn opt(&mut self) -> Result<Option<f64>, String> {
        let flag = self.take(1)?[0];
        let v = self.f64()?;
        match flag {
            0 => Ok(None),
            1 => Ok(Some(v)),
            _ => Err("serialized FMU state has an invalid flag".into()),
        }
    }
}
