//! Assembly of the global stiffness and mass matrices, partitioned into free and restrained DOFs.
//!
//! `K_ff` and `M_ff` share one pattern, so that any Rayleigh or Newmark combination of them is a
//! plain sum of value arrays. The restrained rows (`K_rf`, `M_rf`, `M_rr`) give the support
//! reactions and the inertia of a moving base.

use crate::dynamics::damping::Rayleigh;
use crate::linalg::sparse::Pattern;
use crate::structure::frame::{Frame, DOFS_PER_NODE};

/// Stiffness and mass of a frame on its free DOFs, plus the support rows.
#[derive(Clone, Debug)]
pub struct StructuralMatrices {
    /// Pattern of the free–free blocks.
    pub pattern: Pattern,
    /// Values of K_ff on `pattern`.
    pub stiffness: Vec<f64>,
    /// Values of M_ff on `pattern`.
    pub mass: Vec<f64>,
    /// Rows of K and M that belong to restrained DOFs.
    pub supports: SupportRows,
    /// Global DOF (node · 6 + direction) of each free DOF; empty when the matrices do not
    /// come from a [`Frame`]. The factorisations use it to recognise a planar block chain.
    pub dofs: Vec<usize>,
}

/// The restrained rows of K and M, for reactions and base-motion loads.
#[derive(Clone, Debug, Default)]
pub struct SupportRows {
    /// Global DOF of each restrained row.
    pub dofs: Vec<usize>,
    /// Row r's free-column entries live in `row_ptr[r]..row_ptr[r+1]`.
    row_ptr: Vec<usize>,
    free_col: Vec<usize>,
    k_rf: Vec<f64>,
    m_rf: Vec<f64>,
    /// Row r's restrained-column entries of M (K_rr is not needed: q = 0 on supports).
    rr_ptr: Vec<usize>,
    restrained_col: Vec<usize>,
    m_rr: Vec<f64>,
}

impl StructuralMatrices {
    /// Assembles K and M of every element of the frame.
    pub fn assemble(frame: &Frame) -> Self {
        let n = frame.free_dof_count();
        let element_dofs: Vec<[usize; 12]> = (0..frame.elements.len())
            .map(|e| frame.element_dofs(e))
            .collect();

        // Only entries that some element makes nonzero in K or M: the portal's in-plane and
        // out-of-plane DOFs couple through exact zeros, and leaving those out of the pattern
        // shrinks the products and the factor's fill by about two thirds.
        let element_matrices: Vec<_> = frame
            .elements
            .iter()
            .map(|fe| (fe.element.global_stiffness(), fe.element.global_mass()))
            .collect();
        let free_pairs = element_dofs
            .iter()
            .zip(&element_matrices)
            .flat_map(|(dofs, (k, m))| {
                let mut pairs = Vec::new();
                for i in 0..12 {
                    for j in 0..12 {
                        let nonzero = k[(i, j)] != 0.0 || m[(i, j)] != 0.0;
                        if let (Some(r), Some(c), true) = (
                            frame.free_index(dofs[i]),
                            frame.free_index(dofs[j]),
                            nonzero,
                        ) {
                            pairs.push((r, c));
                        }
                    }
                }
                pairs
            });
        let pattern = Pattern::from_entries(n, free_pairs);

        let restrained = frame.restrained_dofs();
        let restrained_row = |dof: usize| restrained.binary_search(&dof).ok();
        let mut rf: Vec<Vec<(usize, f64, f64)>> = vec![Vec::new(); restrained.len()];
        let mut rr: Vec<Vec<(usize, f64)>> = vec![Vec::new(); restrained.len()];
        let mut stiffness = vec![0.0; pattern.nnz()];
        let mut mass = vec![0.0; pattern.nnz()];

        for ((k, m), dofs) in element_matrices.iter().zip(&element_dofs) {
            for i in 0..12 {
                for j in 0..12 {
                    let (gi, gj) = (dofs[i], dofs[j]);
                    if k[(i, j)] == 0.0 && m[(i, j)] == 0.0 {
                        continue;
                    }
                    match (frame.free_index(gi), frame.free_index(gj)) {
                        (Some(r), Some(c)) => {
                            let p = pattern.position(r, c).expect("pattern holds element pairs");
                            stiffness[p] += k[(i, j)];
                            mass[p] += m[(i, j)];
                        }
                        (None, Some(c)) => {
                            let r = restrained_row(gi).expect("restrained DOF");
                            rf[r].push((c, k[(i, j)], m[(i, j)]));
                        }
                        (None, None) => {
                            let r = restrained_row(gi).expect("restrained DOF");
                            let c = restrained_row(gj).expect("restrained DOF");
                            rr[r].push((c, m[(i, j)]));
                        }
                        (Some(_), None) => {}
                    }
                }
            }
        }
        let supports = SupportRows::from_rows(restrained.to_vec(), rf, rr);
        Self {
            pattern,
            stiffness,
            mass,
            supports,
            dofs: frame.free_dofs().to_vec(),
        }
    }

    /// Number of free DOFs.
    pub fn dim(&self) -> usize {
        self.pattern.dim()
    }

    /// Free-DOF load of a rigid acceleration `accel` of the whole frame (supports included)
    /// along global axis `axis`: -(M_ff r_f + M_fr r_r) accel. With axis Z and accel g this is the
    /// consistent self-weight; with axis Y and the gantry acceleration, the d'Alembert load.
    pub fn rigid_body_inertia_load(&self, frame: &Frame, axis: usize, accel: f64) -> Vec<f64> {
        let r_f = frame.translation_influence(axis);
        let mut load = vec![0.0; self.dim()];
        self.pattern
            .mul_vec_add(&self.mass, -accel, &r_f, &mut load);
        self.supports.add_transposed_mass(axis, -accel, &mut load);
        load
    }
}

impl SupportRows {
    fn from_rows(
        dofs: Vec<usize>,
        rf: Vec<Vec<(usize, f64, f64)>>,
        rr: Vec<Vec<(usize, f64)>>,
    ) -> Self {
        let mut s = SupportRows {
            dofs,
            row_ptr: vec![0],
            rr_ptr: vec![0],
            ..Default::default()
        };
        for row in rf {
            let merged = merge_duplicates(row.into_iter().map(|(c, k, m)| (c, [k, m])));
            for (c, [k, m]) in merged {
                s.free_col.push(c);
                s.k_rf.push(k);
                s.m_rf.push(m);
            }
            s.row_ptr.push(s.free_col.len());
        }
        for row in rr {
            let merged = merge_duplicates(row.into_iter().map(|(c, m)| (c, [m])));
            for (c, [m]) in merged {
                s.restrained_col.push(c);
                s.m_rr.push(m);
            }
            s.rr_ptr.push(s.restrained_col.len());
        }
        s
    }

    /// Number of restrained DOFs.
    pub fn len(&self) -> usize {
        self.dofs.len()
    }

    /// True when nothing is restrained.
    pub fn is_empty(&self) -> bool {
        self.dofs.is_empty()
    }

    /// Support reactions (force of the supports on the structure) on each restrained DOF:
    /// `K_rf q + C_rf q_d + M_rf a_f + M_rr a_r`, with `a_f` and `a_r` the accelerations of the
    /// free and restrained DOFs in an inertial frame (relative acceleration plus base motion).
    pub fn reactions(
        &self,
        q: &[f64],
        q_d: &[f64],
        a_f: &[f64],
        a_r: &[f64],
        damping: Rayleigh,
        out: &mut [f64],
    ) {
        for (r, reaction) in out.iter_mut().enumerate().take(self.len()) {
            let mut sum = 0.0;
            for p in self.row_ptr[r]..self.row_ptr[r + 1] {
                let c = self.free_col[p];
                let (k, m) = (self.k_rf[p], self.m_rf[p]);
                sum +=
                    k * (q[c] + damping.beta_k * q_d[c]) + m * (damping.alpha_m * q_d[c] + a_f[c]);
            }
            for p in self.rr_ptr[r]..self.rr_ptr[r + 1] {
                sum += self.m_rr[p] * a_r[self.restrained_col[p]];
            }
            *reaction = sum;
        }
    }

    /// Sum of reactions per global direction (X, Y, Z forces, then moments' DOF directions
    /// are left out): the resultant force of all supports.
    pub fn resultant_force(&self, reactions: &[f64]) -> [f64; 3] {
        let mut total = [0.0; 3];
        for (dof, r) in self.dofs.iter().zip(reactions) {
            let axis = dof % DOFS_PER_NODE;
            if axis < 3 {
                total[axis] += r;
            }
        }
        total
    }

    /// load += alpha M_fr r_r for a rigid unit translation r_r of the supports along `axis`.
    fn add_transposed_mass(&self, axis: usize, alpha: f64, load: &mut [f64]) {
        for (r, dof) in self.dofs.iter().enumerate() {
            if dof % DOFS_PER_NODE != axis {
                continue;
            }
            for p in self.row_ptr[r]..self.row_ptr[r + 1] {
                load[self.free_col[p]] += alpha * self.m_rf[p];
            }
        }
    }

    /// Restrained-DOF vector of a rigid unit translation along `axis`.
    pub fn translation_influence(&self, axis: usize) -> Vec<f64> {
        self.dofs
            .iter()
            .map(|d| if d % DOFS_PER_NODE == axis { 1.0 } else { 0.0 })
            .collect()
    }
}

/// Sorts by column and sums entries that hit the same column.
fn merge_duplicates<const N: usize>(
    entries: impl Iterator<Item = (usize, [f64; N])>,
) -> Vec<(usize, [f64; N])> {
    let mut v: Vec<(usize, [f64; N])> = entries.collect();
    v.sort_by_key(|e| e.0);
    let mut out: Vec<(usize, [f64; N])> = Vec::with_capacity(v.len());
    for (c, vals) in v {
        match out.last_mut() {
            Some((last, acc)) if *last == c => acc.iter_mut().zip(vals).for_each(|(a, b)| *a += b),
            _ => out.push((c, vals)),
        }
    }
    out
}
