//! The GUID of the model description: a 128-bit FNV-1a hash of the XML text with the value of
//! the `guid` attribute left out, written like a UUID. The FMI 3.0 `instantiationToken` is
//! made the same way from the FMI 3.0 text, with the token's value left out. Shared verbatim by the crate and by
//! `build/build.rs` (which hashes the committed XML), so the two cannot compute it differently.
//! No dependencies on the rest of the crate: this file is `#[path]`-included by the build script.

const FNV128_OFFSET: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
const FNV128_PRIME: u128 = 0x0000_0000_0100_0000_0000_0000_0000_013b;

/// FNV-1a over a sequence of byte slices, as if they were concatenated.
fn fnv1a_128(parts: &[&[u8]]) -> u128 {
    let mut h = FNV128_OFFSET;
    for part in parts {
        for &b in part.iter() {
            h ^= b as u128;
            h = h.wrapping_mul(FNV128_PRIME);
        }
    }
    h
}

/// Split `xml` around the value of its first `<key>="..."` attribute: (before, after), both
/// without the value. `None` if there is no such attribute.
fn split_attribute<'a>(xml: &'a str, key: &str) -> Option<(&'a str, &'a str)> {
    let pattern = format!(" {key}=\"");
    let start = xml.find(&pattern)? + pattern.len();
    let len = xml[start..].find('"')?;
    Some((&xml[..start], &xml[start + len..]))
}

/// Split `xml` around the value of its first `guid="..."` attribute: (before, after), both
/// without the value. `None` if there is no such attribute.
pub fn split_guid(xml: &str) -> Option<(&str, &str)> {
    split_attribute(xml, "guid")
}

/// The value of the `instantiationToken` attribute of an FMI 3.0 `xml`, if any.
pub fn token_attribute(xml: &str) -> Option<&str> {
    let (before, after) = split_attribute(xml, "instantiationToken")?;
    Some(&xml[before.len()..xml.len() - after.len()])
}

/// `instantiationToken` of an FMI 3.0 model description: the hash of the text with the
/// token's value removed, formatted like the GUID.
pub fn token_of_xml(xml: &str) -> Option<String> {
    let (before, after) = split_attribute(xml, "instantiationToken")?;
    Some(uuid_text(fnv1a_128(&[before.as_bytes(), after.as_bytes()])))
}

/// The value of the `guid` attribute of `xml`, if any.
pub fn guid_attribute(xml: &str) -> Option<&str> {
    let (before, after) = split_guid(xml)?;
    Some(&xml[before.len()..xml.len() - after.len()])
}

/// GUID of a model description: `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}` from the hash of the
/// text with the guid value removed. `None` if the text has no guid attribute.
pub fn guid_of_xml(xml: &str) -> Option<String> {
    let (before, after) = split_guid(xml)?;
    Some(uuid_text(fnv1a_128(&[before.as_bytes(), after.as_bytes()])))
}

fn uuid_text(h: u128) -> String {
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}
