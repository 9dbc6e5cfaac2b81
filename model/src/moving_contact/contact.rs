//! The moving contact point on a straight beam: element search, shape functions for the three
//! translations and their first and second derivatives along the arc length s (docs/specification.md §3).
//!
//! In the line's local axes the point's axial u and its lateral v and vertical w are weighted
//! sums of the nodes' displacements and slopes (dv/dx = +theta_z, dw/dx = -theta_y), by the
//! element's own functions or by the smooth interpolation ([`super::interpolation`]).

#[cfg(test)]
use nalgebra::SMatrix;
use nalgebra::{Matrix3, Vector3};

use crate::error::ModelError;
use crate::moving_contact::interpolation::{
    element_weights, smooth_axial_weights, Neighbourhood, NodeWeights,
};
use crate::moving_contact::point::PointShape;
use crate::structure::frame::Frame;

/// Which way the point moves; decides the element at a node (docs/specification.md §3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Travel {
    /// Towards larger s: at a node, the element ahead (starting there).
    Forward,
    /// Towards smaller s: at a node, the element ending there.
    Backward,
}

impl Travel {
    /// Direction of a point moving at speed `s_d` (at rest counts as forward).
    pub fn of_speed(s_d: f64) -> Self {
        if s_d < 0.0 {
            Travel::Backward
        } else {
            Travel::Forward
        }
    }
}

#[derive(Clone, Debug)]
struct LineElement {
    /// Arc position of the element's start node.
    start: f64,
    length: f64,
    rotation: Matrix3<f64>,
    /// Free index of each of the 12 element DOFs.
    free: [Option<usize>; 12],
    /// The global blocks of N for unit shape-function values, from the local axes r_0 (axial),
    /// r_1, r_2 (the rows of the rotation): a node's translations carry the axial function
    /// times r_0 r_0^T and the bending function times r_1 r_1^T + r_2 r_2^T, its rotations
    /// the slope function times r_2 r_1^T - r_1 r_2^T (dv/dx = theta_z, dw/dx = -theta_y).
    projections: [Matrix3<f64>; 3],
}

/// The three projections of [`LineElement::projections`] for local axes `rotation`.
fn projections(rotation: &Matrix3<f64>) -> [Matrix3<f64>; 3] {
    let r = |i: usize| rotation.row(i).transpose();
    let outer = |i: usize, j: usize| r(i) * r(j).transpose();
    [
        outer(0, 0),
        outer(1, 1) + outer(2, 2),
        outer(2, 1) - outer(1, 2),
    ]
}

/// Which functions carry the point along the line (`options.smoothContact`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Interpolation {
    /// The element's own: axial linear, Hermite cubics in bending (docs/specification.md §3).
    #[default]
    Element,
    /// The axial field C² along the line (a quintic Hermite on recovered nodal strains and
    /// their change), bending the element's own (docs/model.md, *The contact interpolation*).
    SmoothAxial,
}

/// A chain of collinear elements along which a point travels (the crane's top beam).
#[derive(Clone, Debug)]
pub struct BeamLine {
    elements: Vec<LineElement>,
    length: f64,
    origin: Vector3<f64>,
    direction: Vector3<f64>,
    interpolation: Interpolation,
}

/// The contact point at one position: where it is and its three shape matrices.
#[derive(Clone, Copy, Debug)]
pub struct ContactPoint {
    /// Index of the element along the line.
    pub element: usize,
    /// Local coordinate in that element, 0..1.
    pub xi: f64,
    /// N: u_c = N^T q.
    pub shape: PointShape,
    /// N' = dN/ds.
    pub slope: PointShape,
    /// N'' = d^2N/ds^2.
    pub curvature: PointShape,
    /// Rows: the element's local axes (axial, out-of-plane, in-plane) in global coordinates.
    pub rotation: Matrix3<f64>,
}

/// The last contact point evaluated, kept while the point stays where it is: the end of a
/// step and the outputs after it ask for the same one. A pure function of its key, so it
/// needs no part in the saved state.
#[derive(Clone, Copy, Debug, Default)]
pub struct LastContact {
    /// Element index and the bits of s.
    key: Option<(usize, u64)>,
    point: Option<ContactPoint>,
}

impl LastContact {
    /// The point kept for element `index` at s, if it is the one kept.
    pub fn cached(&self, index: usize, s: f64) -> Option<&ContactPoint> {
        self.point
            .as_ref()
            .filter(|_| self.key == Some((index, s.to_bits())))
    }

    /// [`BeamLine::contact_point_in`], evaluated only when element or position changed.
    pub fn at(&mut self, line: &BeamLine, index: usize, s: f64) -> ContactPoint {
        let key = Some((index, s.to_bits()));
        match self.point {
            Some(point) if self.key == key => point,
            _ => {
                let point = line.contact_point_in(index, s);
                (self.key, self.point) = (key, Some(point));
                point
            }
        }
    }
}

impl BeamLine {
    /// The line through the given elements, which must be consecutive and collinear
    /// (each starting where the previous one ends).
    pub fn new(frame: &Frame, elements: &[usize]) -> Result<Self, ModelError> {
        let first = elements
            .first()
            .ok_or_else(|| ModelError::parameter("beam line", "empty", "at least one element"))?;
        let origin = frame.nodes[frame.elements[*first].nodes[0]];
        let mut line: Vec<LineElement> = Vec::with_capacity(elements.len());
        let mut start = 0.0;
        let mut previous_end = None;
        for &e in elements {
            let fe = &frame.elements[e];
            if let (Some(end), Some(previous)) = (previous_end, line.last()) {
                if end != fe.nodes[0] {
                    return Err(ModelError::parameter(
                        "beam line",
                        format!("element {e}"),
                        "consecutive elements, each starting at the previous one's end node",
                    ));
                }
                // One set of local axes: the smooth interpolation mixes the elements' DOFs.
                if (fe.element.rotation - previous.rotation).abs().max() > 1e-9 {
                    return Err(ModelError::parameter(
                        "beam line",
                        format!("element {e}"),
                        "collinear elements with the same local axes",
                    ));
                }
            }
            previous_end = Some(fe.nodes[1]);
            let free = frame.element_dofs(e).map(|d| frame.free_index(d));
            line.push(LineElement {
                start,
                length: fe.element.length,
                rotation: fe.element.rotation,
                free,
                projections: projections(&fe.element.rotation),
            });
            start += fe.element.length;
        }
        // The elements share their local axes: the line runs along the first one's.
        let direction = line[0].rotation.row(0).transpose();
        Ok(Self {
            elements: line,
            length: start,
            origin,
            direction,
            interpolation: Interpolation::Element,
        })
    }

    /// The same line with the point carried by `interpolation`.
    pub fn with_interpolation(mut self, interpolation: Interpolation) -> Self {
        self.interpolation = interpolation;
        self
    }

    /// Total length of the line.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Arc positions of the nodes, 0 first and the length last.
    pub fn node_positions(&self) -> Vec<f64> {
        let mut p: Vec<f64> = self.elements.iter().map(|e| e.start).collect();
        p.push(self.length);
        p
    }

    /// Undeformed position of the point at arc position s.
    pub fn position(&self, s: f64) -> Vector3<f64> {
        self.origin + self.direction * s
    }

    /// Element index and local coordinate of arc position s (clamped to the line).
    pub fn locate(&self, s: f64, travel: Travel) -> (usize, f64) {
        let s = s.clamp(0.0, self.length);
        // First element whose start lies beyond s; the point is in the one before it.
        let after = self.elements.partition_point(|e| e.start <= s);
        let mut index = after.saturating_sub(1);
        let at_node = self.elements[index].start == s;
        if at_node && travel == Travel::Backward && index > 0 {
            index -= 1;
        }
        let e = &self.elements[index];
        let xi = ((s - e.start) / e.length).clamp(0.0, 1.0);
        (index, xi)
    }

    /// The contact point at arc position s for a point moving in direction `travel`.
    pub fn contact_point(&self, s: f64, travel: Travel) -> ContactPoint {
        let (index, _) = self.locate(s, travel);
        self.contact_point_in(index, s)
    }

    /// Number of elements along the line.
    pub fn element_count(&self) -> usize {
        self.elements.len()
    }

    /// The contact point at arc position s evaluated in element `index` (s clamped to it): the
    /// shape functions of the element a step is taken in, also at its end nodes.
    pub fn contact_point_in(&self, index: usize, s: f64) -> ContactPoint {
        let e = &self.elements[index];
        let xi = ((s - e.start) / e.length).clamp(0.0, 1.0);
        let (before, after) = (
            index.checked_sub(1).map(|i| &self.elements[i]),
            self.elements.get(index + 1),
        );
        let weights = match self.interpolation {
            Interpolation::Element => element_weights(xi, e.length),
            Interpolation::SmoothAxial => smooth_axial_weights(
                xi,
                &Neighbourhood {
                    before: before.map(|b| b.length),
                    length: e.length,
                    after: after.map(|a| a.length),
                },
            ),
        };
        // The free DOFs of the four nodes: before the element, its ends, after it.
        let nodes: [Option<&[Option<usize>]>; 4] = [
            before.map(|b| &b.free[..6]),
            Some(&e.free[..6]),
            Some(&e.free[6..]),
            after.map(|a| &a.free[6..]),
        ];
        let global = |derivative: usize| {
            let blocks = global_blocks(&e.projections, &weights[derivative]);
            let mut shape = PointShape::default();
            for (node, free) in nodes.iter().enumerate() {
                let Some(free) = free else { continue };
                for (half, block) in blocks[2 * node..2 * node + 2].iter().enumerate() {
                    for component in 0..3 {
                        let row = block.row(component).transpose();
                        if let Some(dof) = free[3 * half + component] {
                            if row != Vector3::zeros() {
                                shape.push(dof, row);
                            }
                        }
                    }
                }
            }
            shape
        };
        ContactPoint {
            element: index,
            xi,
            shape: global(0),
            slope: global(1),
            curvature: global(2),
            rotation: e.rotation,
        }
    }
}

/// N_global = T^T N_local R of one derivative, one 3 x 3 block per node translation and
/// rotation triple of the four nodes: R^T N_block R is the sum of N_block(i, j) r_i r_j^T, the
/// element's projections scaled by the weights (the line's elements share their local axes).
fn global_blocks(
    [along, across, turning]: &[Matrix3<f64>; 3],
    weights: &NodeWeights,
) -> [Matrix3<f64>; 8] {
    std::array::from_fn(|block| {
        let node = block / 2;
        if block % 2 == 0 {
            along * weights.axial[node] + across * weights.transverse[node]
        } else {
            turning * weights.slope[node]
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// N in local axes for the four nodes: row = local DOF (u v w thx thy thz per node),
    /// column = local displacement component (axial, v, w).
    fn local_shape(weights: &NodeWeights) -> SMatrix<f64, 24, 3> {
        let mut n = SMatrix::<f64, 24, 3>::zeros();
        for node in 0..4 {
            let r = 6 * node;
            n[(r, 0)] = weights.axial[node];
            // v (column 1) on v and thz; w (column 2) on w and -thy.
            n[(r + 1, 1)] = weights.transverse[node];
            n[(r + 5, 1)] = weights.slope[node];
            n[(r + 2, 2)] = weights.transverse[node];
            n[(r + 4, 2)] = -weights.slope[node];
        }
        n
    }

    #[test]
    fn projections_give_the_rotated_local_blocks() {
        // R^T N_block R for a skew element (any orientation) against the projections scaled
        // by the weights, for every block and derivative.
        let rotation = *nalgebra::Rotation3::from_euler_angles(0.3, -0.7, 1.1).matrix();
        let projections = projections(&rotation);
        let neighbours = Neighbourhood {
            before: Some(0.5),
            length: 0.6,
            after: Some(0.4),
        };
        for (k, weights) in smooth_axial_weights(0.37, &neighbours).iter().enumerate() {
            let n = local_shape(weights);
            let expected = global_blocks(&projections, weights);
            for (block, projected) in expected.iter().enumerate() {
                let direct = rotation.transpose() * n.fixed_view::<3, 3>(3 * block, 0) * rotation;
                assert!(
                    (direct - projected).abs().max() < 1e-14,
                    "block {block}, N^({k})"
                );
            }
        }
    }

    #[test]
    fn the_elements_own_functions_interpolate_end_values_and_slopes() {
        let l = 0.4;
        let [n0, n1, _] = element_weights(0.0, l).map(|w| local_shape(&w));
        assert_eq!(n0[(8, 2)], 1.0); // w at node a
        assert_eq!(n1[(10, 2)], -1.0); // dw/dx = -theta_y
        assert_eq!(n1[(11, 1)], 1.0); // dv/dx = +theta_z
        let [n0, n1, _] = element_weights(1.0, l).map(|w| local_shape(&w));
        assert!((n0[(14, 2)] - 1.0).abs() < 1e-15);
        assert!((n1[(16, 2)] + 1.0).abs() < 1e-15);
        assert!(n0[(8, 2)].abs() < 1e-15);
    }
}
