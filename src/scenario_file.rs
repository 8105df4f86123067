//! The small TOML subset of the scenario files (`scenarios/*.toml`), read without a dependency
//! and shared by the `origami-robot` runner and the reproduction (`examples/reproduce`), which
//! give the sections their meaning.
//!
//! Accepted: `# comments` (outside strings), `[section]` headers, and `key = value` lines where
//! the value is a finite number (`_` separators allowed), a "string", or a one-line array of
//! numbers `[1, 2.5, 3e2]`. A key may appear once per section.

/// A value on the right of `=`.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Number(f64),
    Text(String),
    Array(Vec<f64>),
}

/// One `key = value` line; `section` is "" before the first header.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub section: String,
    pub key: String,
    pub value: Value,
    /// 1-based line number, for error messages.
    pub line: usize,
}

fn number(s: &str, line: usize) -> Result<f64, String> {
    let s = s.trim().replace('_', "");
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("line {line}: {s:?} is not a finite number")),
    }
}

fn value(s: &str, line: usize) -> Result<Value, String> {
    let s = s.trim();
    if let Some(body) = s.strip_prefix('"') {
        let text = body
            .strip_suffix('"')
            .ok_or_else(|| format!("line {line}: unterminated string"))?;
        return Ok(Value::Text(text.to_string()));
    }
    if let Some(body) = s.strip_prefix('[') {
        let body = body
            .strip_suffix(']')
            .ok_or_else(|| format!("line {line}: arrays must open and close on one line"))?;
        let items = body
            .split(',')
            .map(str::trim)
            .filter(|t| !t.is_empty())
            .map(|t| number(t, line))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(Value::Array(items));
    }
    number(s, line).map(Value::Number)
}

/// Strip a `#` comment that is not inside a string.
fn strip_comment(line: &str) -> &str {
    let mut in_string = false;
    for (i, c) in line.char_indices() {
        match c {
            '"' => in_string = !in_string,
            '#' if !in_string => return &line[..i],
            _ => {}
        }
    }
    line
}

/// Every `key = value` of the text, in file order.
pub fn entries(text: &str) -> Result<Vec<Entry>, String> {
    let mut out: Vec<Entry> = Vec::new();
    let mut section = String::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let body = strip_comment(raw).trim();
        if body.is_empty() {
            continue;
        }
        if let Some(name) = body.strip_prefix('[') {
            section = name
                .strip_suffix(']')
                .ok_or_else(|| format!("line {line}: bad section header"))?
                .trim()
                .to_string();
            continue;
        }
        let (key, v) = body
            .split_once('=')
            .ok_or_else(|| format!("line {line}: expected key = value"))?;
        let key = key.trim().to_string();
        if out.iter().any(|e| e.section == section && e.key == key) {
            return Err(format!("line {line}: {key} given twice in [{section}]"));
        }
        out.push(Entry {
            section: section.clone(),
            key,
            value: value(v, line)?,
            line,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_sections_values_and_comments() {
        let e = entries("name = \"a # b\" # c\n[s]\nx = 1_000.5\ny = [1, 2e1 ,]\n").unwrap();
        assert_eq!(e.len(), 3);
        assert_eq!(e[0].value, Value::Text("a # b".into()));
        assert_eq!((e[1].section.as_str(), e[1].key.as_str()), ("s", "x"));
        assert_eq!(e[1].value, Value::Number(1000.5));
        assert_eq!(e[2].value, Value::Array(vec![1.0, 20.0]));
        assert_eq!(e[2].line, 4);
    }

    #[test]
    fn rejects_what_it_cannot_read() {
        for bad in [
            "x = 1\nx = 2",
            "[s\nx = 1",
            "x 1",
            "x = [1, 2",
            "x = \"a",
            "x = nan",
            "x = 1e999",
        ] {
            assert!(entries(bad).is_err(), "{bad:?}");
        }
        assert!(
            entries("x = 1\n[s]\nx = 2").is_ok(),
            "same key in two sections"
        );
    }
}
