//! The moving contact point on a straight beam: element search, shape functions for the three
//! translations and their first and second derivatives along the arc length s (docs/specification.md §3).
//!
//! In each element's local axes: axial u linear (1 - xi, xi); lateral v and vertical w Hermite
//! cubics H1..H4 on the end displacements and slopes, with dv/dx = +theta_z and dw/dx = -theta_y.

#[cfg(test)]
use nalgebra::SMatrix;
use nalgebra::{Matrix3, Vector3};

use crate::error::ModelError;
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

/// A chain of collinear elements along which a point travels (the crane's top beam).
#[derive(Clone, Debug)]
pub struct BeamLine {
    elements: Vec<LineElement>,
    length: f64,
    origin: Vector3<f64>,
    direction: Vector3<f64>,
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
        let mut line = Vec::with_capacity(elements.len());
        let mut start = 0.0;
        let mut direction = Vector3::zeros();
        let mut previous_end = None;
        for &e in elements {
            let fe = &frame.elements[e];
            let axis = fe.element.rotation.row(0).transpose();
            if let Some(end) = previous_end {
                if end != fe.nodes[0] {
                    return Err(ModelError::parameter(
                        "beam line",
                        format!("element {e}"),
                        "consecutive elements, each starting at the previous one's end node",
                    ));
                }
                if (axis - direction).norm() > 1e-9 {
                    return Err(ModelError::parameter(
                        "beam line",
                        format!("element {e}"),
                        "collinear elements",
                    ));
                }
            }
            direction = axis;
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
        Ok(Self {
            elements: line,
            length: start,
            origin,
            direction,
        })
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
        let values = hermite_values(xi, e.length);
        let global = |derivative: usize| {
            let blocks = global_blocks(&e.projections, &values, derivative);
            let mut shape = PointShape::default();
            for (block, n_block) in blocks.iter().enumerate() {
                for component in 0..3 {
                    let row = n_block.row(component).transpose();
                    if let Some(dof) = e.free[3 * block + component] {
                        if row != Vector3::zeros() {
                            shape.push(dof, row);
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

/// N_global = T^T N_local R of one derivative of the shape functions, one 3 x 3 block per
/// node translation or rotation triple (a, rotations a, b, rotations b): R^T N_block R is the
/// sum of N_block(i, j) r_i r_j^T, the element's projections scaled by the function values.
fn global_blocks(
    [along, across, turning]: &[Matrix3<f64>; 3],
    (bending, axial): &([[f64; 4]; 3], [[f64; 2]; 3]),
    derivative: usize,
) -> [Matrix3<f64>; 4] {
    let (h, a) = (bending[derivative], axial[derivative]);
    [
        along * a[0] + across * h[0],
        turning * h[1],
        along * a[1] + across * h[2],
        turning * h[3],
    ]
}

/// The Hermite cubics H1..H4 on (w_a, slope_a, w_b, slope_b) and the linear axial functions
/// on (u_a, u_b), with their first and second derivatives along the element (x = xi l):
/// `[value, d/dx, d2/dx2]` of each.
fn hermite_values(xi: f64, l: f64) -> ([[f64; 4]; 3], [[f64; 2]; 3]) {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    let h = [
        1.0 - 3.0 * x2 + 2.0 * x3,
        l * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        l * (-x2 + x3),
    ];
    let h1 = [
        (-6.0 * xi + 6.0 * x2) / l,
        1.0 - 4.0 * xi + 3.0 * x2,
        (6.0 * xi - 6.0 * x2) / l,
        -2.0 * xi + 3.0 * x2,
    ];
    let h2 = [
        (-6.0 + 12.0 * xi) / (l * l),
        (-4.0 + 6.0 * xi) / l,
        (6.0 - 12.0 * xi) / (l * l),
        (-2.0 + 6.0 * xi) / l,
    ];
    let axial = [[1.0 - xi, xi], [-1.0 / l, 1.0 / l], [0.0, 0.0]];
    ([h, h1, h2], axial)
}

/// N, N' and N'' in local axes: row = local DOF (u v w thx thy thz per node), column = local
/// displacement component (axial, v, w); derivatives along the element axis.
#[cfg(test)]
fn local_shape_functions(xi: f64, l: f64) -> [SMatrix<f64, 12, 3>; 3] {
    let (bending, axial) = hermite_values(xi, l);
    let mut out = [SMatrix::<f64, 12, 3>::zeros(); 3];
    for (k, hk) in bending.iter().enumerate() {
        let n = &mut out[k];
        n[(0, 0)] = axial[k][0];
        n[(6, 0)] = axial[k][1];
        // v (column 1): DOFs v1, thz1, v2, thz2.
        n[(1, 1)] = hk[0];
        n[(5, 1)] = hk[1];
        n[(7, 1)] = hk[2];
        n[(11, 1)] = hk[3];
        // w (column 2): DOFs w1, -thy1, w2, -thy2.
        n[(2, 2)] = hk[0];
        n[(4, 2)] = -hk[1];
        n[(8, 2)] = hk[2];
        n[(10, 2)] = -hk[3];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_functions_interpolate_end_values_and_slopes() {
        let l = 0.4;
        let [n0, n1, _] = local_shape_functions(0.0, l);
        assert_eq!(n0[(2, 2)], 1.0); // w at node a
        assert_eq!(n1[(4, 2)], -1.0); // dw/dx = -theta_y
        assert_eq!(n1[(5, 1)], 1.0); // dv/dx = +theta_z
        let [n0, n1, _] = local_shape_functions(1.0, l);
        assert!((n0[(8, 2)] - 1.0).abs() < 1e-15);
        assert!((n1[(10, 2)] + 1.0).abs() < 1e-15);
        assert!(n0[(2, 2)].abs() < 1e-15);
    }

    #[test]
    fn projections_give_the_rotated_local_blocks() {
        // R^T N_block R for a skew element (any orientation) against the projections scaled
        // by the shape-function values, for every block and derivative.
        let rotation = *nalgebra::Rotation3::from_euler_angles(0.3, -0.7, 1.1).matrix();
        let projections = projections(&rotation);
        let (l, xi) = (0.6, 0.37);
        let values = hermite_values(xi, l);
        for (k, n) in local_shape_functions(xi, l).iter().enumerate() {
            let expected = global_blocks(&projections, &values, k);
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
    fn derivatives_match_finite_differences() {
        let l = 0.7;
        let d = 1e-6;
        for &xi in &[0.13, 0.5, 0.91] {
            let [_, n1, n2] = local_shape_functions(xi, l);
            let [p0, p1, _] = local_shape_functions(xi + d, l);
            let [m0, m1, _] = local_shape_functions(xi - d, l);
            let fd1 = (p0 - m0) / (2.0 * d * l);
            let fd2 = (p1 - m1) / (2.0 * d * l);
            assert!((fd1 - n1).abs().max() < 1e-7);
            assert!((fd2 - n2).abs().max() < 1e-6);
        }
    }
}
