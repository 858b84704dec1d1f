//! The GPU form of `reconstruct`: per-sample bases, the mean and the first components as flat
//! f32 rows, so a shader rebuilds any individual as base + sum_{i<dims} x_i c_i.
//!
//! Rows (natural units, m samples, k components, `dims` in 0..=k):
//!   rows 0..m   : sample j's base = mean + sum_{dims<=i<k} a_ij c_i
//!   row  m      : the mean alone
//!   rows m+1 .. : components 0..dims
//! `pose_basis` keeps each row's per-frame part (F P values: frame f's block at f P, see
//! `features`), `scalar_basis` its three trailing scalars (forward displacement m, duration s,
//! heading change rad); both row-major.

use crate::features::SCALARS_AT;
use crate::model::Model;
use crate::{Error, Result};

/// `dims` for a basis: 0..=k (0 gives only the per-sample rows, which are then the samples).
fn check_dims(model: &Model, dims: usize) -> Result<()> {
    let k = model.component_count();
    if dims > k {
        return Err(Error::param("dims", format!("must be in 0..={k} (got {dims})")));
    }
    Ok(())
}

/// The rows as f64, summed in f64 like `reconstruct::features` and rounded to f32 only at the end.
fn rows(model: &Model, dims: usize) -> Result<Vec<Vec<f64>>> {
    check_dims(model, dims)?;
    let (m, k) = (model.sample_count(), model.component_count());
    let mean: Vec<f64> = model.mean().iter().map(|&v| v as f64).collect();
    let mut out = Vec::with_capacity(m + 1 + dims);
    for j in 0..m {
        let mut row = mean.clone();
        let a = model.sample_scores(j);
        for (i, &a_ij) in a.iter().enumerate().take(k).skip(dims) {
            for (v, &c) in row.iter_mut().zip(model.component(i)) {
                *v += a_ij * c as f64;
            }
        }
        out.push(row);
    }
    out.push(mean);
    out.extend((0..dims).map(|i| model.component(i).iter().map(|&c| c as f64).collect()));
    Ok(out)
}

/// (m + 1 + dims) x F P values, row r at r F P.
///
/// # Errors
/// `Error::Param` when dims is not in 1..=k.
pub fn pose_basis(model: &Model, dims: usize) -> Result<Vec<f32>> {
    Ok(rows(model, dims)?.iter().flat_map(|r| r[..SCALARS_AT].iter().map(|&v| v as f32)).collect())
}

/// (m + 1 + dims) x 3 values, row r at 3 r.
///
/// # Errors
/// `Error::Param` when dims is not in 1..=k.
pub fn scalar_basis(model: &Model, dims: usize) -> Result<Vec<f32>> {
    Ok(rows(model, dims)?
        .iter()
        .flat_map(|r| r[SCALARS_AT..SCALARS_AT + 3].iter().map(|&v| v as f32))
        .collect())
}
