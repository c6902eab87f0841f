//! JSON has no NaN: serde_json writes an empty run's NaN rates as `null`, and these read
//! them back.

use serde::Deserialize;

/// Reads a number the report wrote as `null` (JSON has no NaN; an empty run's rates are
/// NaN) back as NaN.
pub fn nan_if_null<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// [`nan_if_null`] for every number of a list.
pub fn nan_if_null_each<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    let values = Vec::<Option<f64>>::deserialize(d)?;
    Ok(values.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect())
}
