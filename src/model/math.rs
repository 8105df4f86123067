//! Scalar types. Physics code is written once, generic over [`Scalar`], so that the same
//! equations run on `f64` and on forward-mode dual numbers (exact Jacobians).

/// The floating-point type of the model (SI units throughout).
pub type Real = f64;

/// A real number or a (nested) dual number over [`Real`].
pub trait Scalar: num_dual::DualNum<Real> + Copy {}
impl<T: num_dual::DualNum<Real> + Copy> Scalar for T {}

/// Lift a constant into any scalar type.
#[inline(always)]
pub fn c<S: Scalar>(x: Real) -> S {
    S::from(x)
}
