//! FMU states (fmi2GetFMUstate & co.) and their serialized form.
//!
//! Layout (little endian):
//! `magic "ORBTFMUS"` | `version u32` | `total size u64` | `GUID (38 bytes)` | `mode u32` |
//! `time f64` | `tolerance flag u8, f64` | `stop-time flag u8, f64` | `x: NX f64` |
//! `u: NU f64` | `drive_mode i32` | `number of real parameters u32` | `parameters f64 ...` |
//! `FNV-1a 32-bit checksum of everything before it`.
//! A blob with another magic, version, size, GUID or checksum is refused.
use super::state::ModelState;
use crate::model::{DriveMode, Inputs, Real, Robot, RobotParams, StateVec, NX};
use crate::variables::{input_mut, input_ref, Access, NU, VARIABLES};

const MAGIC: &[u8; 8] = b"ORBTFMUS";
const VERSION: u32 = 1;

/// Everything that defines the trajectory of an instance from now on.
#[derive(Clone, Copy)]
pub struct FmuState {
    pub mode: ModelState,
    pub time: Real,
    pub tolerance: Option<Real>,
    pub stop_time: Option<Real>,
    pub x: StateVec<Real>,
    pub u: Inputs<Real>,
    pub params: RobotParams,
    pub robot: Robot,
}

fn fnv1a_32(bytes: &[u8]) -> u32 {
    let mut h: u32 = 0x811c_9dc5;
    for &b in bytes {
        h ^= b as u32;
        h = h.wrapping_mul(0x0100_0193);
    }
    h
}

/// A real parameter: name, getter, setter.
type ParamAccess = (
    &'static str,
    fn(&RobotParams) -> Real,
    fn(&mut RobotParams, Real),
);

fn real_params() -> impl Iterator<Item = ParamAccess> {
    VARIABLES.iter().filter_map(|v| match v.access {
        Access::Param { get, set } => Some((v.name, get, set)),
        _ => None,
    })
}

fn put_opt(out: &mut Vec<u8>, v: Option<Real>) {
    out.push(v.is_some() as u8);
    out.extend_from_slice(&v.unwrap_or(0.0).to_le_bytes());
}

impl FmuState {
    /// The serialized bytes.
    pub fn serialize(&self, guid: &str) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.serialized_size(guid));
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&0u64.to_le_bytes()); // size, patched below
        out.extend_from_slice(guid.as_bytes());
        out.extend_from_slice(&self.mode.0.to_le_bytes());
        out.extend_from_slice(&self.time.to_le_bytes());
        put_opt(&mut out, self.tolerance);
        put_opt(&mut out, self.stop_time);
        for v in &self.x {
            out.extend_from_slice(&v.to_le_bytes());
        }
        for i in 0..NU {
            out.extend_from_slice(&input_ref(&self.u, i).to_le_bytes());
        }
        out.extend_from_slice(&(self.params.drive_mode as i32).to_le_bytes());
        let n = real_params().count() as u32;
        out.extend_from_slice(&n.to_le_bytes());
        for (_, get, _) in real_params() {
            out.extend_from_slice(&get(&self.params).to_le_bytes());
        }
        let size = (out.len() + 4) as u64;
        out[12..20].copy_from_slice(&size.to_le_bytes());
        let sum = fnv1a_32(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    pub fn serialized_size(&self, guid: &str) -> usize {
        8 + 4
            + 8
            + guid.len()
            + 4
            + 8
            + 9
            + 9
            + 8 * NX
            + 8 * NU
            + 4
            + 4
            + 8 * real_params().count()
            + 4
    }

    /// Parse and validate a blob (header, checksum, values, parameters via `Robot::new`).
    pub fn deserialize(bytes: &[u8], guid: &str) -> Result<FmuState, String> {
        let mut r = Reader { bytes, pos: 0 };
        if r.take(8)? != MAGIC {
            return Err("not a serialized OrigamiRobot FMU state (wrong magic)".into());
        }
        let version = r.u32()?;
        if version != VERSION {
            return Err(format!(
                "serialized FMU state version {version} is not supported (expected {VERSION})"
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
        if r.take(guid.len())? != guid.as_bytes() {
            return Err("serialized FMU state belongs to another model (GUID mismatch)".into());
        }
        let mode_bits = r.u32()?;
        let mode = ModelState::from_bits(mode_bits)
            .ok_or_else(|| format!("serialized FMU state has an invalid mode {mode_bits}"))?;
        let time = r.f64()?;
        let tolerance = r.opt()?;
        let stop_time = r.opt()?;
        let mut x = [0.0; NX];
        for v in x.iter_mut() {
            *v = r.f64()?;
        }
        let mut u = Inputs::default();
        for i in 0..NU {
            *input_mut(&mut u, i) = r.f64()?;
        }
        let dm = r.u32()? as i32;
        let mut params = RobotParams {
            drive_mode: DriveMode::from_int(dm)
                .ok_or_else(|| format!("serialized FMU state has an invalid drive_mode {dm}"))?,
            ..RobotParams::default()
        };
        let n = r.u32()? as usize;
        if n != real_params().count() {
            return Err(format!(
                "serialized FMU state has {n} parameters, this model has {}",
                real_params().count()
            ));
        }
        for (_, _, set) in real_params() {
            set(&mut params, r.f64()?);
        }
        if r.pos != body.len() {
            return Err("serialized FMU state has trailing bytes".into());
        }
        if !time.is_finite() || x.iter().any(|v| !v.is_finite()) {
            return Err("serialized FMU state holds a non-finite time or state".into());
        }
        u.check()
            .map_err(|e| format!("serialized FMU state: {e}"))?;
        let robot = Robot::new(params).map_err(|e| format!("serialized FMU state: {e}"))?;
        Ok(FmuState {
            mode,
            time,
            tolerance,
            stop_time,
            x,
            u,
            params,
            robot,
        })
    }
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
