//! A material point of the structure seen through shape functions: `u_p = N^T q` maps the
//! free DOFs to the point's three global displacement components, and `N f` distributes a point
//! force onto them (the same functions both ways, so virtual work is consistent).

use nalgebra::Vector3;

/// At most the DOFs of four nodes contribute: an element's and its neighbours' far ends (the
/// smooth interpolation).
pub const MAX_ENTRIES: usize = 24;

/// Sparse 3-column shape matrix N over the free DOFs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointShape {
    dofs: [usize; MAX_ENTRIES],
    rows: [Vector3<f64>; MAX_ENTRIES],
    len: usize,
}

impl Default for PointShape {
    fn default() -> Self {
        Self {
            dofs: [0; MAX_ENTRIES],
            rows: [Vector3::zeros(); MAX_ENTRIES],
            len: 0,
        }
    }
}

impl PointShape {
    /// Adds the row of N for free DOF `dof` (its contribution to the X, Y, Z displacement).
    pub fn push(&mut self, dof: usize, row: Vector3<f64>) {
        assert!(
            self.len < MAX_ENTRIES,
            "a point shape spans at most four nodes"
        );
        self.dofs[self.len] = dof;
        self.rows[self.len] = row;
        self.len += 1;
    }

    /// The (free DOF, row of N) pairs.
    pub fn entries(&self) -> impl Iterator<Item = (usize, &Vector3<f64>)> {
        self.dofs[..self.len]
            .iter()
            .copied()
            .zip(&self.rows[..self.len])
    }

    /// N^T q: the point's displacement (or velocity, acceleration) from a free-DOF vector.
    pub fn interpolate(&self, q: &[f64]) -> Vector3<f64> {
        self.entries().map(|(d, row)| row * q[d]).sum()
    }

    /// out += N f: distributes a point force onto the free DOFs.
    pub fn distribute(&self, force: &Vector3<f64>, out: &mut [f64]) {
        for (d, row) in self.entries() {
            out[d] += row.dot(force);
        }
    }
}
