//! Linear statics: `K_ff q = f` and the support reactions `K_rf q`.

use crate::dynamics::damping::Rayleigh;
use crate::error::ModelError;
use crate::linalg::cholesky::FactorisedMatrix;
use crate::structure::assembly::StructuralMatrices;
use crate::structure::frame::{Dof, Frame};

/// Displacements of the free DOFs and reactions on the restrained ones.
#[derive(Clone, Debug)]
pub struct StaticSolution {
    pub q: Vec<f64>,
    /// Force of the supports on the structure, one per restrained DOF.
    pub reactions: Vec<f64>,
}

/// Solves the static equilibrium under a free-DOF load.
pub fn solve_static(
    matrices: &StructuralMatrices,
    load: &[f64],
) -> Result<StaticSolution, ModelError> {
    let mut stiffness =
        FactorisedMatrix::new(&matrices.pattern, &matrices.dofs, &matrices.stiffness)?;
    let mut q = stiffness.solve(load);
    // Iterative refinement: stiff members (large EA/l next to small EI/l^3) make K ill
    // conditioned; two residual corrections recover the digits the factorisation lost.
    let mut residual = vec![0.0; q.len()];
    for _ in 0..2 {
        residual.copy_from_slice(load);
        matrices
            .pattern
            .mul_vec_add(&matrices.stiffness, -1.0, &q, &mut residual);
        stiffness.solve_in_place(&mut residual);
        q.iter_mut().zip(&residual).for_each(|(qi, ri)| *qi += ri);
    }
    let zero = vec![0.0; q.len()];
    let mut reactions = vec![0.0; matrices.supports.len()];
    let no_base_motion = vec![0.0; matrices.supports.len()];
    matrices.supports.reactions(
        &q,
        &zero,
        &zero,
        &no_base_motion,
        Rayleigh::NONE,
        &mut reactions,
    );
    Ok(StaticSolution { q, reactions })
}

/// Adds a nodal force or moment to a free-DOF load vector; a load on a restrained DOF goes
/// straight into the support and is ignored here.
pub fn add_nodal_load(frame: &Frame, node: usize, dof: Dof, value: f64, load: &mut [f64]) {
    if let Some(i) = frame.free_index(Frame::global_dof(node, dof)) {
        load[i] += value;
    }
}

/// The free-DOF value of a node's DOF (0 when restrained).
pub fn nodal_value(frame: &Frame, q: &[f64], node: usize, dof: Dof) -> f64 {
    frame
        .free_index(Frame::global_dof(node, dof))
        .map_or(0.0, |i| q[i])
}
