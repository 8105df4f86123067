//! Input signals of a scenario, evaluated inside the right-hand side: a constant, or an
//! offset plus sums of sinusoids, ramps and steps (the paper's soil forcing is a sum of two
//! sinusoids, Sec. 5), or a piecewise-linear table. Only the corners of ramps, steps and
//! tables are breakpoints where an integrator must stop; sinusoids never restart it.
use serde::Deserialize;

/// `a sin(omega t + phase)`: `[amplitude, omega rad/s, phase rad]`.
pub type Sine = [f64; 3];
/// `[t0, t1, rise]`: adds 0 before t0, `rise` after t1, linearly in between.
pub type Ramp = [f64; 3];
/// `[time, height]`: adds `height` from `time` on.
pub type Step = [f64; 2];

#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Analytic {
    #[serde(default)]
    pub offset: f64,
    #[serde(default)]
    pub sines: Vec<Sine>,
    #[serde(default)]
    pub ramps: Vec<Ramp>,
    #[serde(default)]
    pub steps: Vec<Step>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Signal {
    Analytic(Analytic),
    /// Piecewise linear through (time[i], value[i]), held constant outside.
    Table {
        time: Vec<f64>,
        value: Vec<f64>,
    },
}

impl Signal {
    /// Whether the value is the same at every time (an offset alone, or a one-point table).
    pub fn is_constant(&self) -> bool {
        match self {
            Signal::Analytic(a) => a.sines.is_empty() && a.ramps.is_empty() && a.steps.is_empty(),
            Signal::Table { value, .. } => value.iter().all(|v| v.to_bits() == value[0].to_bits()),
        }
    }

    pub fn constant(v: f64) -> Signal {
        Signal::Analytic(Analytic {
            offset: v,
            ..Analytic::default()
        })
    }

    pub fn table(time: Vec<f64>, value: Vec<f64>) -> Result<Signal, String> {
        if time.is_empty() || time.len() != value.len() {
            return Err(format!(
                "a table needs as many values ({}) as times ({}), at least one",
                value.len(),
                time.len()
            ));
        }
        if time.windows(2).any(|w| w[1] <= w[0]) {
            return Err("table times must increase strictly".into());
        }
        if time.iter().chain(&value).any(|v| !v.is_finite()) {
            return Err("a table holds a non-finite number".into());
        }
        Ok(Signal::Table { time, value })
    }

    /// Check an analytic signal's numbers.
    pub fn validate(&self) -> Result<(), String> {
        if let Signal::Analytic(a) = self {
            let all = std::iter::once(a.offset)
                .chain(a.sines.iter().flatten().copied())
                .chain(a.ramps.iter().flatten().copied())
                .chain(a.steps.iter().flatten().copied());
            if all.clone().any(|v| !v.is_finite()) {
                return Err("a signal holds a non-finite number".into());
            }
            if let Some(r) = a.ramps.iter().find(|r| r[1] <= r[0]) {
                return Err(format!("ramp {r:?}: t1 must be after t0"));
            }
        }
        Ok(())
    }

    /// The value at t.
    pub fn value(&self, t: f64) -> f64 {
        self.value_with(t, |[_, w, phase], _| (w * t + phase).sin())
    }

    /// The value at t with its sinusoids taken from a [`SineBank`] it was registered in
    /// (`index` from [`SineBank::register`]): the same number as [`Signal::value`].
    pub fn value_from(&self, t: f64, sines: &[f64], index: &[usize]) -> f64 {
        self.value_with(t, |_, k| sines[index[k]])
    }

    /// The value at t, `sin(k, sine)` giving sin(omega t + phase) of the k-th sinusoid.
    #[inline]
    fn value_with(&self, t: f64, sin: impl Fn(&Sine, usize) -> f64) -> f64 {
        match self {
            Signal::Analytic(a) => {
                let mut v = a.offset;
                for (k, sine) in a.sines.iter().enumerate() {
                    v += sine[0] * sin(sine, k);
                }
                for [t0, t1, rise] in &a.ramps {
                    v += rise * ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
                }
                for [ts, h] in &a.steps {
                    if t >= *ts {
                        v += h;
                    }
                }
                v
            }
            Signal::Table { time, value } => {
                let k = time.partition_point(|&ti| ti <= t);
                if k == 0 {
                    value[0]
                } else if k == time.len() {
                    value[k - 1]
                } else {
                    let s = (t - time[k - 1]) / (time[k] - time[k - 1]);
                    value[k - 1] + s * (value[k] - value[k - 1])
                }
            }
        }
    }

    /// The right-hand slope at t (the one that holds until the next breakpoint).
    pub fn slope(&self, t: f64) -> f64 {
        match self {
            Signal::Analytic(a) => {
                let mut d = 0.0;
                for [amp, w, phase] in &a.sines {
                    d += amp * w * (w * t + phase).cos();
                }
                for [t0, t1, rise] in &a.ramps {
                    if t >= *t0 && t < *t1 {
                        d += rise / (t1 - t0);
                    }
                }
                d
            }
            Signal::Table { time, value } => {
                let k = time.partition_point(|&ti| ti <= t);
                if k == 0 || k == time.len() {
                    0.0
                } else {
                    (value[k] - value[k - 1]) / (time[k] - time[k - 1])
                }
            }
        }
    }

    /// The highest angular frequency of its sinusoids [rad/s] (0 for none).
    pub fn max_omega(&self) -> f64 {
        match self {
            Signal::Analytic(a) => a.sines.iter().map(|s| s[1].abs()).fold(0.0, f64::max),
            Signal::Table { .. } => 0.0,
        }
    }

    /// The instants where the signal or its slope jumps.
    pub fn breakpoints(&self) -> Vec<f64> {
        match self {
            Signal::Analytic(a) => a
                .ramps
                .iter()
                .flat_map(|r| [r[0], r[1]])
                .chain(a.steps.iter().map(|s| s[0]))
                .collect(),
            Signal::Table { time, .. } => time.clone(),
        }
    }
}

/// A number (a constant) or a table of analytic terms.
impl<'de> Deserialize<'de> for Signal {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Signal, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Signal;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number or a table with offset, sines, ramps, steps")
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Signal, E> {
                Ok(Signal::constant(v))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Signal, E> {
                Ok(Signal::constant(v as f64))
            }
            fn visit_map<M: serde::de::MapAccess<'de>>(self, m: M) -> Result<Signal, M::Error> {
                let a = Analytic::deserialize(serde::de::value::MapAccessDeserializer::new(m))?;
                let s = Signal::Analytic(a);
                s.validate().map_err(serde::de::Error::custom)?;
                Ok(s)
            }
        }
        d.deserialize_any(V)
    }
}

/// The distinct sinusoids (omega, phase) of several signals, each evaluated once per time:
/// the paper's forcing drives both wheels at the same two frequencies, so four sines per
/// evaluation become two.
#[derive(Debug, Clone, Default)]
pub struct SineBank {
    /// (omega, phase) of each distinct sinusoid.
    keys: Vec<(f64, f64)>,
    values: Vec<f64>,
    /// The time `values` belong to.
    at: Option<f64>,
}

impl SineBank {
    /// Add a signal's sinusoids (those not there yet); returns where each of them is.
    pub fn register(&mut self, signal: &Signal) -> Vec<usize> {
        let Signal::Analytic(a) = signal else {
            return Vec::new();
        };
        self.at = None;
        a.sines
            .iter()
            .map(|&[_, w, phase]| {
                let same = |&(kw, kp): &(f64, f64)| {
                    kw.to_bits() == w.to_bits() && kp.to_bits() == phase.to_bits()
                };
                self.keys.iter().position(same).unwrap_or_else(|| {
                    self.keys.push((w, phase));
                    self.values.push(0.0);
                    self.keys.len() - 1
                })
            })
            .collect()
    }

    /// Every registered sin(omega t + phase) at t (computed when t changed).
    pub fn at(&mut self, t: f64) -> &[f64] {
        if self.at.map_or(true, |a| a.to_bits() != t.to_bits()) {
            for (v, (w, phase)) in self.values.iter_mut().zip(&self.keys) {
                *v = (w * t + phase).sin();
            }
            self.at = Some(t);
        }
        &self.values
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_signals_are_told_apart() {
        assert!(Signal::constant(2.0).is_constant());
        let with = |f: fn(&mut Analytic)| {
            let mut a = Analytic {
                offset: 1.0,
                ..Analytic::default()
            };
            f(&mut a);
            Signal::Analytic(a).is_constant()
        };
        assert!(with(|_| ()));
        assert!(!with(|a| a.sines.push([1.0, 2.0, 0.0])));
        assert!(!with(|a| a.ramps.push([0.0, 1.0, 2.0])));
        assert!(!with(|a| a.steps.push([1.0, 2.0])));
        let table = |v: Vec<f64>| Signal::table(vec![0.0, 1.0, 2.0], v).unwrap().is_constant();
        assert!(table(vec![3.0, 3.0, 3.0]));
        assert!(!table(vec![3.0, 3.0, 4.0]));
        assert!(!table(vec![4.0, 3.0, 3.0]));
    }

    #[test]
    fn analytic_terms_and_their_slopes() {
        let s = Signal::Analytic(Analytic {
            offset: 1.0,
            sines: vec![[2.0, 3.0, 0.5]],
            ramps: vec![[1.0, 3.0, 4.0]],
            steps: vec![[2.5, -0.5]],
        });
        let f = |t: f64| {
            1.0 + 2.0 * (3.0 * t + 0.5).sin()
                + 2.0 * ((t - 1.0).clamp(0.0, 2.0))
                + if t >= 2.5 { -0.5 } else { 0.0 }
        };
        for t in [0.0, 0.9, 1.0, 1.7, 2.5, 2.9, 3.0, 7.0] {
            assert!((s.value(t) - f(t)).abs() < 1e-14, "{t}");
            // The slope is the one-sided derivative away from the breakpoints.
            let h = 1e-6;
            let fd = (f(t + h) - f(t)) / h;
            if ![2.5].contains(&t) {
                assert!(
                    (s.slope(t) - fd).abs() < 1e-4,
                    "slope at {t}: {} {fd}",
                    s.slope(t)
                );
            }
        }
        assert_eq!(s.breakpoints(), vec![1.0, 3.0, 2.5]);
    }

    #[test]
    fn a_sine_bank_gives_every_signal_its_own_value_to_the_bit() {
        let sig = |sines: Vec<Sine>| {
            Signal::Analytic(Analytic {
                offset: 0.25,
                sines,
                ramps: vec![[0.5, 1.5, 2.0]],
                steps: vec![[1.0, 3.0]],
            })
        };
        // The Fig. 25 forcing on both wheels: shared frequencies, other amplitudes; and a
        // phase that makes a third sinusoid.
        let a = sig(vec![[10.0, 200.0, 0.0], [0.5, 300.0, 0.0]]);
        let b = sig(vec![[10.0, 200.0, 0.0], [1.5, 300.0, 0.0]]);
        let c = sig(vec![[1.5, 300.0, 0.7]]);
        let mut bank = SineBank::default();
        let (ia, ib, ic) = (bank.register(&a), bank.register(&b), bank.register(&c));
        assert_eq!((&ia, &ib, &ic), (&vec![0, 1], &vec![0, 1], &vec![2]));
        assert!(bank.register(&Signal::constant(1.0)).is_empty());
        for t in [0.0, 0.3, 1.0, 1.2, 7.77, 1e3] {
            let sines = bank.at(t).to_vec();
            for (s, i) in [(&a, &ia), (&b, &ib), (&c, &ic)] {
                assert_eq!(s.value_from(t, &sines, i).to_bits(), s.value(t).to_bits());
            }
        }
        // A new time recomputes; the same time again keeps the values.
        let v = bank.at(2.0).to_vec();
        assert_eq!(v[0], (200.0f64 * 2.0).sin());
        assert_eq!(bank.at(2.0), &v[..]);
    }

    #[test]
    fn tables_interpolate_and_hold() {
        let s = Signal::table(vec![0.0, 2.0, 3.0], vec![288.0, 288.0, 360.0]).unwrap();
        assert_eq!(s.value(-1.0), 288.0);
        assert_eq!(s.value(2.5), 324.0);
        assert_eq!(s.value(3.0), 360.0);
        assert_eq!(s.value(9.0), 360.0);
        assert_eq!(s.slope(2.0), 72.0);
        assert_eq!(s.slope(1.0), 0.0);
        assert_eq!(s.slope(3.0), 0.0);
        assert!(Signal::table(vec![0.0, 0.0], vec![1.0, 2.0]).is_err());
        assert!(Signal::table(vec![0.0, 1.0], vec![1.0]).is_err());
        assert!(Signal::table(vec![0.0, 1.0], vec![1.0, f64::NAN]).is_err());
    }

    #[test]
    fn parses_numbers_and_tables_and_names_unknown_keys() {
        #[derive(Deserialize)]
        struct T {
            a: Signal,
            b: Signal,
        }
        let t: T =
            toml::from_str("a = 2\nb = { offset = 1.0, sines = [[10.0, 200.0, 0.0]] }").unwrap();
        assert_eq!(t.a, Signal::constant(2.0));
        assert!((t.b.value(0.01) - (1.0 + 10.0 * 2.0f64.sin())).abs() < 1e-12);
        let e = toml::from_str::<T>("a = 2\nb = { offest = 1.0 }")
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("offest") && e.contains("line 2"), "{e}");
        let e = toml::from_str::<T>("a = 2\nb = { ramps = [[1.0, 1.0, 1.0]] }")
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("t1 must be after t0"), "{e}");
    }
}
