//! Block-tridiagonal Cholesky factorisation for a frame in the X–Z plane whose nodes are
//! numbered along one chain (the portal: left column up, beam across, right column down; the
//! textbook beams).
//!
//! In such a frame the in-plane DOFs (u_X, u_Z, θ_Y) and the out-of-plane DOFs (u_Y, θ_X, θ_Z)
//! couple only through exact zeros, and a node couples only with its neighbours in the chain.
//! K, M and every combination of them are then two independent block-tridiagonal matrices of
//! 3 × 3 blocks with the same shape, one per plane. Their Cholesky factors are block
//! bidiagonal, without fill (Golub & Van Loan, §4.5.3). Both planes are factorised and solved
//! side by side, one in each lane of a pair of doubles: the loops carry no indices and compile
//! to packed arithmetic (about a hundred instructions per node and solve, both planes).
//!
//! A DOF's slot is `6 chain_position + direction`: with its lane `direction % 2` (0 in-plane,
//! 1 out-of-plane) and its place in its plane's block `direction / 2` (u_X, u_Z, θ_Y and u_Y,
//! θ_X, θ_Z). For a 3D frame with every DOF of its chain nodes free that is the frame's own
//! free-DOF numbering, and a vector is solved where it lies. A DOF the supports or the planar
//! switch restrain leaves its slot empty: an identity row, so it solves to zero.

use crate::error::ModelError;
use crate::linalg::sparse::Pattern;
use crate::structure::frame::DOFS_PER_NODE;

/// A value of the in-plane lane and of the out-of-plane lane.
type Lanes = [f64; 2];

/// One node's three DOFs in each plane.
type NodeVector = [Lanes; 3];

/// A 3 × 3 block per plane, row-major: `block[i][j]` couples DOF i with DOF j.
type Block = [[Lanes; 3]; 3];

const ZERO: Lanes = [0.0; 2];
const ZERO_BLOCK: Block = [[ZERO; 3]; 3];

/// Values per plane block.
const BLOCK_LEN: usize = 9;

/// Where a stored entry of the pattern goes: a diagonal block, a block below the diagonal,
/// or nowhere (the entries above the diagonal are the transposes of those below).
const SKIP: usize = usize::MAX;

/// How a pattern on a frame's free DOFs maps onto the two planes' block chains.
#[derive(Clone, Debug)]
pub struct BlockChainLayout {
    /// Free DOFs.
    n: usize,
    /// Nodes in the chain.
    blocks: usize,
    /// Slot of each free DOF; `None` when the slots are the free DOFs themselves.
    slots: Option<Vec<usize>>,
    /// For each stored entry of the pattern, its place among the diagonal blocks' values
    /// (`< blocks * 18`), among the sub-diagonal blocks' values (from `blocks * 18` on), or
    /// [`SKIP`].
    destination: Vec<usize>,
    /// Slots no free DOF occupies (restrained DOFs of a chain node).
    empty_slots: Vec<usize>,
}

/// A value's index in the flat storage of blocks: block b, entry (i, j), lane.
fn block_value(b: usize, i: usize, j: usize, lane: usize) -> usize {
    ((b * 3 + i) * 3 + j) * 2 + lane
}

impl BlockChainLayout {
    /// The layout of `pattern` when `dofs` (the global DOF, node · 6 + direction, of each
    /// free DOF) describe a frame in the X–Z plane numbered along a chain; `None` otherwise
    /// (the general sparse factorisation then applies).
    pub fn detect(pattern: &Pattern, dofs: &[usize]) -> Option<Self> {
        let n = pattern.dim();
        if n == 0 || dofs.len() != n {
            return None;
        }
        let slot_of = chain_slots(dofs)?;
        let blocks = slot_of[n - 1] / DOFS_PER_NODE + 1;
        let (col_ptr, row_idx) = pattern.raw();
        let mut destination = Vec::with_capacity(row_idx.len());
        for c in 0..n {
            for &r in &row_idx[col_ptr[c]..col_ptr[c + 1]] {
                destination.push(entry_destination(slot_of[r], slot_of[c], blocks)?);
            }
        }
        let mut occupied = vec![false; blocks * DOFS_PER_NODE];
        slot_of.iter().for_each(|&s| occupied[s] = true);
        let empty_slots = (0..occupied.len()).filter(|&s| !occupied[s]).collect();
        let identity = slot_of.iter().enumerate().all(|(i, &s)| i == s);
        Some(Self {
            n,
            blocks,
            slots: (!identity).then_some(slot_of),
            destination,
            empty_slots,
        })
    }

    /// Free DOFs.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Nodes in the chain.
    pub fn blocks(&self) -> usize {
        self.blocks
    }
}

/// Slots of the free DOFs, if their nodes come in chain order (each node's DOFs together).
fn chain_slots(dofs: &[usize]) -> Option<Vec<usize>> {
    let mut slots = Vec::with_capacity(dofs.len());
    let mut position = 0;
    let mut previous: Option<(usize, usize)> = None;
    for &dof in dofs {
        let (node, direction) = (dof / DOFS_PER_NODE, dof % DOFS_PER_NODE);
        match previous {
            Some((p, d)) if p == node && direction <= d => return None,
            Some((p, _)) if p != node => position += 1,
            _ => {}
        }
        previous = Some((node, direction));
        slots.push(position * DOFS_PER_NODE + direction);
    }
    Some(slots)
}

/// Where the entry (row slot, column slot) goes, or `None` if it breaks the block chain
/// (couples the planes, or nodes that are not neighbours in the chain).
fn entry_destination(row: usize, col: usize, blocks: usize) -> Option<usize> {
    let (row_block, row_dir) = (row / DOFS_PER_NODE, row % DOFS_PER_NODE);
    let (col_block, col_dir) = (col / DOFS_PER_NODE, col % DOFS_PER_NODE);
    let lane = row_dir % 2;
    if col_dir % 2 != lane {
        return None;
    }
    let (i, j) = (row_dir / 2, col_dir / 2);
    if row_block == col_block {
        Some(block_value(row_block, i, j, lane))
    } else if row_block == col_block + 1 {
        Some(blocks * BLOCK_LEN * 2 + block_value(col_block, i, j, lane))
    } else if row_block + 1 == col_block {
        Some(SKIP)
    } else {
        None
    }
}

impl BlockChainLayout {
    /// Writes the diagonal blocks and the blocks below them of the matrix with `values` on
    /// the pattern; empty slots get `empty_diagonal` on the diagonal.
    fn assemble_into(
        &self,
        values: &[f64],
        empty_diagonal: f64,
        diagonal: &mut [Block],
        below: &mut [Block],
    ) {
        diagonal.fill(ZERO_BLOCK);
        below.fill(ZERO_BLOCK);
        let diagonal_len = self.blocks * BLOCK_LEN * 2;
        for (&d, &v) in self.destination.iter().zip(values) {
            if d == SKIP {
                continue;
            }
            let (blocks, d) = if d < diagonal_len {
                (&mut *diagonal, d)
            } else {
                (&mut *below, d - diagonal_len)
            };
            let (b, r) = (d / (BLOCK_LEN * 2), d % (BLOCK_LEN * 2));
            blocks[b][r / 6][(r / 2) % 3][r % 2] += v;
        }
        for &s in &self.empty_slots {
            let (b, dir) = (s / DOFS_PER_NODE, s % DOFS_PER_NODE);
            diagonal[b][dir / 2][dir / 2][dir % 2] = empty_diagonal;
        }
    }

    /// `v` viewed as node vectors in slot order: itself when the slots are the free DOFs,
    /// else gathered into `work`.
    fn read<'a>(&self, v: &'a [f64], work: &'a mut [NodeVector]) -> &'a [NodeVector] {
        match &self.slots {
            None => v.as_chunks::<2>().0.as_chunks::<3>().0,
            Some(slots) => {
                gather(slots, v, work);
                work
            }
        }
    }

    /// Runs `f` on `v` viewed as node vectors in slot order: in place when the slots are
    /// the free DOFs, else gathered into `work` and scattered back.
    fn update(&self, v: &mut [f64], work: &mut [NodeVector], f: impl FnOnce(&mut [NodeVector])) {
        match &self.slots {
            None => f(v.as_chunks_mut::<2>().0.as_chunks_mut::<3>().0),
            Some(slots) => {
                gather(slots, v, work);
                f(work);
                scatter(slots, work, v);
            }
        }
    }
}

/// The numeric factor L of a block-tridiagonal matrix on a [`BlockChainLayout`], kept in the
/// form its solve runs fastest in: per node, L_bb^-1 and the couplings to the neighbours
/// premultiplied by it, so that the chain through the nodes carries one 3 × 3 product per
/// node each way (the substitutions inside a node are off that chain).
#[derive(Clone, Debug)]
pub struct BlockChainFactor {
    nodes: Vec<FactorNode>,
    /// Factorisation scratch: A_bb and A_(b+1)b, then L_bb and L_(b+1)b.
    diagonal: Vec<Block>,
    below: Vec<Block>,
    /// The right-hand side in slot order, for layouts that are not the identity.
    work: Vec<NodeVector>,
}

/// One node of a [`BlockChainFactor`].
#[derive(Clone, Copy, Debug)]
struct FactorNode {
    /// L_bb^-1 (lower triangular).
    inverse: Block,
    /// E_b = L_bb^-1 L_b(b-1): forward, y_b = L_bb^-1 x_b - E_b y_(b-1).
    from_previous: Block,
    /// F_b = L_bb^-T L_(b+1)b^T: backward, x_b = L_bb^-T y_b - F_b x_(b+1).
    from_next: Block,
}

impl BlockChainFactor {
    /// Storage for a factor on `layout`.
    pub fn new(layout: &BlockChainLayout) -> Self {
        let b = layout.blocks;
        let node = FactorNode {
            inverse: ZERO_BLOCK,
            from_previous: ZERO_BLOCK,
            from_next: ZERO_BLOCK,
        };
        Self {
            nodes: vec![node; b],
            diagonal: vec![ZERO_BLOCK; b],
            below: vec![ZERO_BLOCK; b],
            work: vec![[ZERO; 3]; b],
        }
    }

    /// Factorises the matrix with `values` on the layout's pattern; fails if it is not
    /// positive definite.
    pub fn factorize(
        &mut self,
        layout: &BlockChainLayout,
        values: &[f64],
    ) -> Result<(), ModelError> {
        layout.assemble_into(values, 1.0, &mut self.diagonal, &mut self.below);
        // In place, node by node: A_bb becomes L_bb and A_(b+1)b becomes L_(b+1)b.
        let mut coupling = ZERO_BLOCK;
        for (d, c) in self.diagonal.iter_mut().zip(self.below.iter_mut()) {
            let mut schur = *d;
            subtract_outer(&mut schur, &coupling);
            *d = cholesky_3x3(&schur).ok_or_else(|| {
                ModelError::Singular(
                    "the matrix is not positive definite (a mechanism, or a missing support)"
                        .into(),
                )
            })?;
            *c = right_solve_transposed(c, d);
            coupling = *c;
        }
        let previous = std::iter::once(&ZERO_BLOCK).chain(&self.below);
        let factor = self.diagonal.iter().zip(&self.below).zip(previous);
        for (node, ((l, c), c_previous)) in self.nodes.iter_mut().zip(factor) {
            let inverse = inverse_lower(l);
            *node = FactorNode {
                inverse,
                from_previous: mul_blocks(&inverse, c_previous),
                from_next: mul_blocks(&transpose(&inverse), &transpose(c)),
            };
        }
        Ok(())
    }

    /// Solves A x = b in place for one right-hand side in free-DOF order.
    pub fn solve_in_place(&mut self, layout: &BlockChainLayout, rhs: &mut [f64]) {
        let nodes = &self.nodes;
        layout.update(rhs, &mut self.work, |x| solve_nodes(nodes, x));
    }
}

/// L^-T L^-1 x for x in slot order, node by node: forward through the chain, then back.
fn solve_nodes(nodes: &[FactorNode], x: &mut [NodeVector]) {
    let mut previous = [ZERO; 3];
    for (xb, node) in x.iter_mut().zip(nodes) {
        let own = mul_block(&node.inverse, xb);
        previous = sub(&own, &mul_block(&node.from_previous, &previous));
        *xb = previous;
    }
    let mut next = [ZERO; 3];
    for (xb, node) in x.iter_mut().zip(nodes).rev() {
        let own = mul_block_transposed(&node.inverse, xb);
        next = sub(&own, &mul_block(&node.from_next, &next));
        *xb = next;
    }
}

/// Two symmetric matrices on one block chain (M and K of a step), for `out += A x + B y` in
/// one pass over the nodes.
#[derive(Clone, Debug)]
pub struct BlockChainPair {
    /// Per node: the diagonal blocks of A and B, then their blocks below the diagonal.
    nodes: Vec<[Block; 4]>,
    /// x, y and out in slot order, for layouts that are not the identity.
    work: [Vec<NodeVector>; 3],
}

impl BlockChainPair {
    /// A and B with `a` and `b` on the layout's pattern.
    pub fn new(layout: &BlockChainLayout, a: &[f64], b: &[f64]) -> Self {
        let blocks = layout.blocks;
        let mut parts = [(); 4].map(|_| vec![ZERO_BLOCK; blocks]);
        let [da, db, ba, bb] = &mut parts;
        layout.assemble_into(a, 0.0, da, ba);
        layout.assemble_into(b, 0.0, db, bb);
        let nodes = (0..blocks).map(|n| [da[n], db[n], ba[n], bb[n]]).collect();
        Self {
            nodes,
            work: [(); 3].map(|_| vec![[ZERO; 3]; blocks]),
        }
    }

    /// out += A x + B y (free-DOF order).
    pub fn mul_vec_add(
        &mut self,
        layout: &BlockChainLayout,
        x: &[f64],
        y: &[f64],
        out: &mut [f64],
    ) {
        let [wx, wy, wo] = &mut self.work;
        let (x, y) = (layout.read(x, wx), layout.read(y, wy));
        layout.update(out, wo, |out| multiply_nodes(&self.nodes, x, y, out));
    }
}

/// out_b += sum over the neighbours c of b of A_bc x_c + B_bc y_c, with A_b(b-1) the block
/// below the diagonal of node b - 1 and A_b(b+1) the transpose of node b's.
fn multiply_nodes(
    nodes: &[[Block; 4]],
    x: &[NodeVector],
    y: &[NodeVector],
    out: &mut [NodeVector],
) {
    let zero = [ZERO; 3];
    let last = nodes.len() - 1;
    for (b, (o, node)) in out.iter_mut().zip(nodes).enumerate() {
        let [da, db, ..] = node;
        let mut sum = add(&mul_block(da, &x[b]), &mul_block(db, &y[b]));
        if b > 0 {
            let [.., ba, bb] = &nodes[b - 1];
            sum = add(&sum, &mul_block(ba, &x[b - 1]));
            sum = add(&sum, &mul_block(bb, &y[b - 1]));
        }
        let (xn, yn) = if b < last {
            (&x[b + 1], &y[b + 1])
        } else {
            (&zero, &zero)
        };
        let [.., ba, bb] = node;
        sum = add(&sum, &mul_block_transposed(ba, xn));
        sum = add(&sum, &mul_block_transposed(bb, yn));
        *o = add(o, &sum);
    }
}

/// Copies a right-hand side into slot order; empty slots read zero.
fn gather(slots: &[usize], rhs: &[f64], work: &mut [NodeVector]) {
    work.fill([ZERO; 3]);
    for (&s, &v) in slots.iter().zip(rhs) {
        let dir = s % DOFS_PER_NODE;
        work[s / DOFS_PER_NODE][dir / 2][dir % 2] = v;
    }
}

/// Copies a solution from slot order back to free-DOF order.
fn scatter(slots: &[usize], work: &[NodeVector], rhs: &mut [f64]) {
    for (&s, v) in slots.iter().zip(rhs.iter_mut()) {
        let dir = s % DOFS_PER_NODE;
        *v = work[s / DOFS_PER_NODE][dir / 2][dir % 2];
    }
}

fn mul(a: Lanes, b: Lanes) -> Lanes {
    [a[0] * b[0], a[1] * b[1]]
}

fn minus(a: Lanes, b: Lanes) -> Lanes {
    [a[0] - b[0], a[1] - b[1]]
}

/// a - b c, lane by lane.
fn minus_product(a: Lanes, b: Lanes, c: Lanes) -> Lanes {
    minus(a, mul(b, c))
}

fn add(a: &NodeVector, b: &NodeVector) -> NodeVector {
    std::array::from_fn(|i| [a[i][0] + b[i][0], a[i][1] + b[i][1]])
}

fn sub(a: &NodeVector, b: &NodeVector) -> NodeVector {
    std::array::from_fn(|i| minus(a[i], b[i]))
}

/// B x.
fn mul_block(b: &Block, x: &NodeVector) -> NodeVector {
    std::array::from_fn(|i| {
        let [p, q, r] = [mul(b[i][0], x[0]), mul(b[i][1], x[1]), mul(b[i][2], x[2])];
        [p[0] + q[0] + r[0], p[1] + q[1] + r[1]]
    })
}

/// B^T x.
fn mul_block_transposed(b: &Block, x: &NodeVector) -> NodeVector {
    std::array::from_fn(|j| {
        let [p, q, r] = [mul(b[0][j], x[0]), mul(b[1][j], x[1]), mul(b[2][j], x[2])];
        [p[0] + q[0] + r[0], p[1] + q[1] + r[1]]
    })
}

/// S -= C C^T (the Schur complement of the previous node).
fn subtract_outer(s: &mut Block, c: &Block) {
    for (s_i, c_i) in s.iter_mut().zip(c) {
        for (s_ij, c_j) in s_i.iter_mut().zip(c) {
            *s_ij = dot_from(*s_ij, c_i, c_j);
        }
    }
}

/// a - sum_k b_k c_k, lane by lane.
fn dot_from(a: Lanes, b: &[Lanes], c: &[Lanes]) -> Lanes {
    b.iter()
        .zip(c)
        .fold(a, |sum, (&b, &c)| minus_product(sum, b, c))
}

/// The lower Cholesky factor of a symmetric 3 × 3 block in each lane, reciprocal diagonal;
/// `None` if a pivot is not positive (or not finite).
fn cholesky_3x3(s: &Block) -> Option<Block> {
    let mut l = ZERO_BLOCK;
    for j in 0..3 {
        let pivot = dot_from(s[j][j], &l[j][..j], &l[j][..j]);
        if !pivot.iter().all(|p| p.is_finite() && *p > 0.0) {
            return None;
        }
        let inverse = pivot.map(|p| 1.0 / p.sqrt());
        l[j][j] = inverse;
        for i in j + 1..3 {
            let v = dot_from(s[i][j], &l[i][..j], &l[j][..j]);
            l[i][j] = mul(v, inverse);
        }
    }
    Some(l)
}

/// X with X L^T = B: the sub-diagonal block of the factor, row by row by forward substitution.
fn right_solve_transposed(b: &Block, l: &Block) -> Block {
    let mut x = ZERO_BLOCK;
    for (x_i, b_i) in x.iter_mut().zip(b) {
        for (j, l_j) in l.iter().enumerate() {
            let v = dot_from(b_i[j], &l_j[..j], &x_i[..j]);
            x_i[j] = mul(v, l_j[j]);
        }
    }
    x
}

/// L^-1 of a lower triangular block with reciprocal diagonal d: row by row,
/// (L^-1)_ij = -d_i sum_{j <= k < i} L_ik (L^-1)_kj.
fn inverse_lower(l: &Block) -> Block {
    let mut inverse = ZERO_BLOCK;
    for i in 0..3 {
        inverse[i][i] = l[i][i];
        for j in 0..i {
            let column: [Lanes; 3] = std::array::from_fn(|k| inverse[k][j]);
            let sum = dot_from(ZERO, &l[i][j..i], &column[j..i]);
            inverse[i][j] = mul(sum, l[i][i]);
        }
    }
    inverse
}

/// A B.
fn mul_blocks(a: &Block, b: &Block) -> Block {
    let bt = transpose(b);
    std::array::from_fn(|i| std::array::from_fn(|j| minus(ZERO, dot_from(ZERO, &a[i], &bt[j]))))
}

fn transpose(a: &Block) -> Block {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::cholesky::{FactorisedMatrix, SymbolicFactor};
    use crate::structure::assembly::StructuralMatrices;
    use crate::structure::section::{Material, Section};
    use crate::structure::structures::{straight_beam, BeamSupports, PortalParameters};

    fn portal(planar: bool) -> StructuralMatrices {
        let p = PortalParameters {
            planar,
            ..Default::default()
        };
        StructuralMatrices::assemble(&p.build().unwrap().frame)
    }

    fn beam(supports: BeamSupports, planar: bool) -> StructuralMatrices {
        let (frame, _) = straight_beam(
            12.0,
            20,
            Material::STEEL,
            Section::IPE_300,
            supports,
            planar,
        )
        .unwrap();
        StructuralMatrices::assemble(&frame)
    }

    /// A Newmark-like effective matrix K + c M, for a well-conditioned test system.
    fn effective(m: &StructuralMatrices, c: f64) -> Vec<f64> {
        m.stiffness
            .iter()
            .zip(&m.mass)
            .map(|(k, m)| k + c * m)
            .collect()
    }

    fn rhs(n: usize) -> Vec<f64> {
        (0..n).map(|i| (0.37 * i as f64).sin() + 0.1).collect()
    }

    fn relative_difference(a: &[f64], b: &[f64]) -> f64 {
        let scale = b.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        a.iter()
            .zip(b)
            .fold(0.0f64, |s, (x, y)| s.max((x - y).abs()))
            / scale
    }

    #[test]
    fn the_portal_and_the_beams_are_block_chains() {
        // The 3D portal's free DOFs are its slots: no gather. With the planar switch (or a
        // beam's restrained end DOFs) some slots are empty and the solve gathers.
        // One block per free node: the beam's and both columns' nodes less the two clamped
        // bases, the corners counted once.
        let p = PortalParameters::default();
        let free_nodes = p.top_elements + 2 * p.leg_elements - 1;
        let m = portal(false);
        let layout = BlockChainLayout::detect(&m.pattern, &m.dofs).expect("a chain");
        assert!(layout.slots.is_none() && layout.empty_slots.is_empty());
        assert_eq!(layout.blocks(), free_nodes);
        let m = portal(true);
        let layout = BlockChainLayout::detect(&m.pattern, &m.dofs).expect("a chain");
        // The planar switch empties the three out-of-plane slots of every node.
        assert_eq!(layout.empty_slots.len(), 3 * free_nodes);
        for supports in [
            BeamSupports::SimplySupported,
            BeamSupports::ClampedClamped,
            BeamSupports::Cantilever,
        ] {
            for planar in [false, true] {
                let m = beam(supports, planar);
                assert!(BlockChainLayout::detect(&m.pattern, &m.dofs).is_some());
            }
        }
    }

    #[test]
    fn solves_agree_with_the_sparse_factorisation() {
        // The same matrices solved by faer's sparse Cholesky (AMD order): both are backward
        // stable, so they agree to a few eps times the condition number of K + c M.
        for m in [
            portal(false),
            portal(true),
            beam(BeamSupports::SimplySupported, false),
            beam(BeamSupports::Cantilever, true),
        ] {
            let values = effective(&m, 4.0e4);
            let b = rhs(m.dim());
            let chain = FactorisedMatrix::new(&m.pattern, &m.dofs, &values)
                .unwrap()
                .solve(&b);
            let sparse = FactorisedMatrix::new(&m.pattern, &[], &values)
                .unwrap()
                .solve(&b);
            let difference = relative_difference(&chain, &sparse);
            assert!(difference < 1e-11, "difference {difference:e}");
            // And the residual of the chain's solution itself.
            let mut r = b.clone();
            m.pattern.mul_vec_add(&values, -1.0, &chain, &mut r);
            let residual = r.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            assert!(residual < 1e-9, "residual {residual:e}");
        }
    }

    #[test]
    fn the_paired_product_is_m_x_plus_k_y() {
        for m in [portal(false), portal(true)] {
            let layout = BlockChainLayout::detect(&m.pattern, &m.dofs).unwrap();
            let mut pair = BlockChainPair::new(&layout, &m.mass, &m.stiffness);
            let (x, y) = (
                rhs(m.dim()),
                rhs(m.dim()).iter().map(|v| v * 1e-4).collect::<Vec<_>>(),
            );
            let mut out = vec![1.0; m.dim()];
            pair.mul_vec_add(&layout, &x, &y, &mut out);
            let mut expected = vec![1.0; m.dim()];
            m.pattern.mul_vec_add(&m.mass, 1.0, &x, &mut expected);
            m.pattern.mul_vec_add(&m.stiffness, 1.0, &y, &mut expected);
            let difference = relative_difference(&out, &expected);
            assert!(difference < 1e-14, "difference {difference:e}");
        }
    }

    #[test]
    fn a_pattern_that_couples_the_planes_or_distant_nodes_is_not_a_chain() {
        let m = portal(false);
        let (col_ptr, rows) = m.pattern.raw();
        let entries: Vec<(usize, usize)> = (0..m.dim())
            .flat_map(|c| {
                rows[col_ptr[c]..col_ptr[c + 1]]
                    .iter()
                    .map(move |&r| (r, c))
            })
            .collect();
        // u_X with u_Y of the same node (a point inertia along a skew cable does this).
        let mut skew = entries.clone();
        skew.extend([(60, 61), (61, 60)]);
        let skew = Pattern::from_entries(m.dim(), skew);
        assert!(BlockChainLayout::detect(&skew, &m.dofs).is_none());
        // Node 3 with node 10 (a brace).
        let mut brace = entries;
        brace.extend([(18, 60), (60, 18)]);
        let brace = Pattern::from_entries(m.dim(), brace);
        assert!(BlockChainLayout::detect(&brace, &m.dofs).is_none());
        // Without DOF numbers there is nothing to detect.
        assert!(SymbolicFactor::analyse(&m.pattern, &[])
            .unwrap()
            .block_chain()
            .is_none());
    }

    #[test]
    fn a_matrix_that_is_not_positive_definite_is_refused() {
        let m = portal(false);
        let mut values = m.stiffness.clone();
        let p = m.pattern.position(100, 100).unwrap();
        values[p] = -values[p];
        let error = FactorisedMatrix::new(&m.pattern, &m.dofs, &values).unwrap_err();
        assert!(
            format!("{error}").contains("not positive definite"),
            "{error}"
        );
        values[p] = f64::NAN;
        assert!(FactorisedMatrix::new(&m.pattern, &m.dofs, &values).is_err());
    }

    #[test]
    fn a_non_finite_right_hand_side_does_not_poison_later_solves() {
        // The planar portal solves through the gathered slots; a NaN in one solve must not
        // stay in the empty slots and spoil the next.
        let m = portal(true);
        let values = effective(&m, 4.0e4);
        let mut f = FactorisedMatrix::new(&m.pattern, &m.dofs, &values).unwrap();
        let b = rhs(m.dim());
        let clean = f.solve(&b);
        let mut bad = b.clone();
        bad[7] = f64::NAN;
        assert!(f.solve(&bad).iter().any(|v| v.is_nan()));
        assert_eq!(f.solve(&b), clean);
    }
}
