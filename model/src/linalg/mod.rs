//! Linear algebra of the frame's matrices: the sparse pattern, the sparse Cholesky factor, the block chains of the frame's two planes.

pub mod block_chain;
pub mod cholesky;
pub mod sparse;
