//! Start values from the FMU's own resources: an FMU whose `resources/` folder holds
//! [`START_FILE`] starts from the values listed there instead of the table's defaults, as if
//! an importer had set them right after instantiation (and `fmi2Reset` returns to them).
//!
//! The project's SSP archives carry such configured copies of the FMUs, with the same values
//! as their parameter bindings and as the `start` attributes of the copy's
//! `modelDescription.xml`: masters that ignore an archive's bindings (fmpy's `simulate_ssp`,
//! fmucontainer) then run the system as it was designed, and masters that apply them set the
//! same values again.
//!
//! The format is text, one `name = value` per line (a real or an integer, as the variable's
//! type asks); blank lines and lines starting with `#` are skipped. Every value is checked as
//! `fmi2SetReal` / `fmi2SetInteger` check it; a file that fails names its line, and the
//! instantiation fails.
use super::instance::Instance;
use crate::fmu::{Access, FmuModel};

/// The file's name inside `resources/`.
pub const START_FILE: &str = "start_values.txt";

/// The longest file read [bytes]: far more than the largest table needs.
const MAX_BYTES: u64 = 1 << 20;

/// `(name, value)` of every line of `text`, or the first line that cannot be read.
pub fn parse(text: &str) -> Result<Vec<(&str, f64)>, String> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let bad = |why: &str| format!("{START_FILE} line {}: {why}: {line:?}", n + 1);
        let (name, value) = line
            .split_once('=')
            .ok_or_else(|| bad("expected `name = value`"))?;
        let value: f64 = value
            .trim()
            .parse()
            .map_err(|_| bad("the value is not a number"))?;
        out.push((name.trim(), value));
    }
    Ok(out)
}

/// The text of a start file for `values` (the inverse of [`parse`]).
pub fn write(values: &[(&str, &str)]) -> String {
    let mut s = String::from(
        "# Start values of this configured FMU (the same as the start attributes of its\n\
         # modelDescription.xml), applied at instantiation: name = value\n",
    );
    for (k, v) in values {
        s.push_str(&format!("{k} = {v}\n"));
    }
    s
}

impl<M: FmuModel> Instance<M> {
    /// Apply `resources/start_values.txt` if the FMU has one (see the module documentation);
    /// returns how many values it set.
    pub fn apply_start_file(&mut self) -> Result<usize, String> {
        let Some(path) = self.resource_path.as_ref().map(|p| p.join(START_FILE)) else {
            return Ok(0);
        };
        let Ok(meta) = std::fs::metadata(&path) else {
            return Ok(0);
        };
        if meta.len() > MAX_BYTES {
            return Err(format!(
                "{} is {} bytes, more than a start file may be ({MAX_BYTES})",
                path.display(),
                meta.len()
            ));
        }
        let text = std::fs::read_to_string(&path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let values = parse(&text)?;
        for (name, value) in &values {
            let vr = M::info()
                .vr_of(name)
                .ok_or_else(|| format!("{START_FILE}: {name} is not a variable of this FMU"))?;
            let v = &M::info().variables[vr as usize];
            let r = match v.access {
                Access::Integer { .. } => {
                    if value.fract() != 0.0 || value.abs() > f64::from(i32::MAX) {
                        return Err(format!(
                            "{START_FILE}: {name} = {value:?} is not an integer"
                        ));
                    }
                    self.set_integer(&[vr], &[*value as i32])
                }
                _ => self.set_real(&[vr], &[*value]),
            };
            r.map_err(|p| format!("{START_FILE}: {}", p.message))?;
        }
        // The configured values are where fmi2Reset returns to.
        self.model()
            .map_err(|p| format!("{START_FILE}: {}", p.message))?;
        self.start.params = self.params;
        self.start.model = self.model.clone().expect("built above");
        self.start.x.copy_from_slice(&self.x);
        self.start.u.copy_from_slice(&self.u);
        self.start.disc.copy_from_slice(&self.disc);
        Ok(values.len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_round_trip_and_bad_ones_are_named() {
        let text = write(&[("v", "2.0"), ("drive_mode", "2")]);
        assert_eq!(parse(&text).unwrap(), vec![("v", 2.0), ("drive_mode", 2.0)]);
        assert_eq!(parse("\n# c\n  x =1e-3 \n").unwrap(), vec![("x", 1e-3)]);
        let e = parse("a = 1\nb 2\n").unwrap_err();
        assert!(e.contains("line 2") && e.contains("name = value"), "{e}");
        let e = parse("a = one\n").unwrap_err();
        assert!(e.contains("line 1") && e.contains("not a number"), "{e}");
    }
}
