//! How the contact point sees the beam line: the weights of the nodes around it in the point's
//! displacement and its first two derivatives along the line (docs/model.md, *The contact
//! interpolation*).
//!
//! Two interpolations, both exact for rigid motions, equal to the nodal values at the nodes and
//! with the element's Hermite cubics in bending:
//!
//! - the element's own (docs/specification.md §3), axial linear. Its slope jumps at every node,
//!   and the moving load's axial share, distributed by it, kinks there: the beam's stiff axial
//!   modes answer each crossing with a ringing the step cannot follow.
//! - the smooth axial field: per element a quintic Hermite on the nodal displacement, the mean of
//!   the two adjacent elements' strains and their difference over the mean length. It is C²
//!   along the line, exact for quadratic fields on equal elements, and reaches one node further
//!   on each side. The bending cubics' curvature jump at a node needs no such treatment (taking
//!   it out changed no force by more than 5 %, docs/model.md), and smoothing it too would move
//!   the nodal moments under the load.

/// Where the nodes' weights apply: the element's length and those of its neighbours along the
/// line (none at the line's ends).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Neighbourhood {
    pub before: Option<f64>,
    pub length: f64,
    pub after: Option<f64>,
}

/// The weights of the four nodes (the one before the element, its start, its end, the one
/// after it) for one derivative along the line: on the axial translation, on the transverse
/// translations, on the slopes (the rotations as dv/dx, dw/dx).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NodeWeights {
    pub axial: [f64; 4],
    pub transverse: [f64; 4],
    pub slope: [f64; 4],
}

/// The element's own functions at `xi` for `[value, d/dx, d²/dx²]`: linear axial, Hermite
/// cubics in bending; the neighbours get no weight.
pub fn element_weights(xi: f64, l: f64) -> [NodeWeights; 3] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    let cubic = [
        [
            1.0 - 3.0 * x2 + 2.0 * x3,
            l * (xi - 2.0 * x2 + x3),
            3.0 * x2 - 2.0 * x3,
            l * (-x2 + x3),
        ],
        [
            (-6.0 * xi + 6.0 * x2) / l,
            1.0 - 4.0 * xi + 3.0 * x2,
            (6.0 * xi - 6.0 * x2) / l,
            -2.0 * xi + 3.0 * x2,
        ],
        [
            (-6.0 + 12.0 * xi) / (l * l),
            (-4.0 + 6.0 * xi) / l,
            (6.0 - 12.0 * xi) / (l * l),
            (-2.0 + 6.0 * xi) / l,
        ],
    ];
    let linear = [[1.0 - xi, xi], [-1.0 / l, 1.0 / l], [0.0, 0.0]];
    std::array::from_fn(|k| {
        let [w_a, s_a, w_b, s_b] = cubic[k];
        NodeWeights {
            axial: [0.0, linear[k][0], linear[k][1], 0.0],
            transverse: [0.0, w_a, w_b, 0.0],
            slope: [0.0, s_a, s_b, 0.0],
        }
    })
}

/// The smooth axial field's weights at `xi` for `[value, d/dx, d²/dx²]` (bending the
/// element's own).
pub fn smooth_axial_weights(xi: f64, n: &Neighbourhood) -> [NodeWeights; 3] {
    let quintic = quintic_hermite(xi, n.length);
    let axial = axial_data(n);
    let own = element_weights(xi, n.length);
    std::array::from_fn(|k| NodeWeights {
        axial: std::array::from_fn(|node| (0..6).map(|i| quintic[k][i] * axial[i][node]).sum()),
        ..own[k]
    })
}

/// The quintic Hermite functions on (f_a, f'_a, f''_a, f_b, f'_b, f''_b), derivatives along
/// x = xi l: `[value, d/dx, d²/dx²]` of each.
fn quintic_hermite(xi: f64, l: f64) -> [[f64; 6]; 3] {
    let (x2, x3, x4, x5) = (xi * xi, xi.powi(3), xi.powi(4), xi.powi(5));
    let value = [
        1.0 - 10.0 * x3 + 15.0 * x4 - 6.0 * x5,
        l * (xi - 6.0 * x3 + 8.0 * x4 - 3.0 * x5),
        l * l * 0.5 * (x2 - 3.0 * x3 + 3.0 * x4 - x5),
        10.0 * x3 - 15.0 * x4 + 6.0 * x5,
        l * (-4.0 * x3 + 7.0 * x4 - 3.0 * x5),
        l * l * 0.5 * (x3 - 2.0 * x4 + x5),
    ];
    let h0 = (-30.0 * x2 + 60.0 * x3 - 30.0 * x4) / l;
    let first = [
        h0,
        1.0 - 18.0 * x2 + 32.0 * x3 - 15.0 * x4,
        l * 0.5 * (2.0 * xi - 9.0 * x2 + 12.0 * x3 - 5.0 * x4),
        -h0,
        -12.0 * x2 + 28.0 * x3 - 15.0 * x4,
        l * 0.5 * (3.0 * x2 - 8.0 * x3 + 5.0 * x4),
    ];
    let h0 = (-60.0 * xi + 180.0 * x2 - 120.0 * x3) / (l * l);
    let second = [
        h0,
        (-36.0 * xi + 96.0 * x2 - 60.0 * x3) / l,
        0.5 * (2.0 - 18.0 * xi + 36.0 * x2 - 20.0 * x3),
        -h0,
        (-24.0 * xi + 84.0 * x2 - 60.0 * x3) / l,
        0.5 * (6.0 * xi - 24.0 * x2 + 20.0 * x3),
    ];
    [value, first, second]
}

/// The axial quintic's nodal data as weights on the four nodes' axial displacements: the
/// value, the mean of the two elements' strains, their difference over the mean length (the
/// element's strain and no second derivative at the line's ends). Exact for quadratic fields
/// on equal elements.
fn axial_data(n: &Neighbourhood) -> [[f64; 4]; 6] {
    let strain = |first: usize, l: f64| {
        let mut w = [0.0; 4];
        (w[first], w[first + 1]) = (-1.0 / l, 1.0 / l);
        w
    };
    let own = strain(1, n.length);
    let mean = |a: [f64; 4], b: [f64; 4]| std::array::from_fn(|j| 0.5 * (a[j] + b[j]));
    let change =
        |a: [f64; 4], b: [f64; 4], span: f64| std::array::from_fn(|j| (b[j] - a[j]) / span);
    let (slope_a, second_a) = match n.before {
        Some(lp) => {
            let before = strain(0, lp);
            (
                mean(before, own),
                change(before, own, 0.5 * (lp + n.length)),
            )
        }
        None => (own, [0.0; 4]),
    };
    let (slope_b, second_b) = match n.after {
        Some(lq) => {
            let after = strain(2, lq);
            (mean(own, after), change(own, after, 0.5 * (n.length + lq)))
        }
        None => (own, [0.0; 4]),
    };
    [
        [0.0, 1.0, 0.0, 0.0],
        slope_a,
        second_a,
        [0.0, 0.0, 1.0, 0.0],
        slope_b,
        second_b,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    const NEIGHBOURS: Neighbourhood = Neighbourhood {
        before: Some(0.5),
        length: 0.4,
        after: Some(0.3),
    };

    /// The interpolated field and its derivatives for nodal data: axial `u`, transverse `w` and
    /// slopes `s` of the four nodes.
    fn field(weights: &NodeWeights, u: [f64; 4], w: [f64; 4], s: [f64; 4]) -> (f64, f64) {
        let dot = |a: [f64; 4], b: [f64; 4]| (0..4).map(|j| a[j] * b[j]).sum::<f64>();
        (
            dot(weights.axial, u),
            dot(weights.transverse, w) + dot(weights.slope, s),
        )
    }

    #[test]
    fn quintic_functions_interpolate_their_end_data() {
        let l = 0.7;
        let at = |xi: f64| quintic_hermite(xi, l);
        let (a, b) = (at(0.0), at(1.0));
        let expected_a = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        for k in 0..3 {
            for i in 0..3 {
                assert!((a[k][i] - expected_a[k][i]).abs() < 1e-12, "f^({k}) at a");
                assert!(a[k][i + 3].abs() < 1e-12);
                assert!(
                    (b[k][i + 3] - expected_a[k][i]).abs() < 1e-12,
                    "f^({k}) at b"
                );
                assert!(b[k][i].abs() < 1e-12);
            }
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let d = 1e-6;
        for xi in [0.13, 0.5, 0.91] {
            for weights in [
                |xi: f64| smooth_axial_weights(xi, &NEIGHBOURS),
                |xi: f64| element_weights(xi, NEIGHBOURS.length),
            ] {
                let (p, m, w) = (weights(xi + d), weights(xi - d), weights(xi));
                for k in 0..2 {
                    let fd = |a: [f64; 4], b: [f64; 4], c: [f64; 4]| {
                        (0..4).all(|j| {
                            ((a[j] - b[j]) / (2.0 * d * NEIGHBOURS.length) - c[j]).abs() < 1e-6
                        })
                    };
                    assert!(fd(p[k].axial, m[k].axial, w[k + 1].axial));
                    assert!(fd(p[k].transverse, m[k].transverse, w[k + 1].transverse));
                    assert!(fd(p[k].slope, m[k].slope, w[k + 1].slope));
                }
            }
        }
    }

    #[test]
    fn the_smooth_axial_field_is_c2_across_a_node() {
        // Elements of 0.5, 0.4, 0.3 and 0.6 with nodes 0..4: arbitrary nodal data; at the node
        // between the second and the third element both sides give one value, slope, curvature
        // of the axial field (and one value and slope of the bending cubics).
        let u = [0.3, -0.1, 0.7, 0.2, -0.4];
        let w = [0.1, 0.5, -0.2, 0.4, 0.0];
        let s = [1.0, -2.0, 0.5, 0.3, -0.7];
        let left = Neighbourhood {
            before: Some(0.5),
            length: 0.4,
            after: Some(0.3),
        };
        let right = Neighbourhood {
            before: Some(0.4),
            length: 0.3,
            after: Some(0.6),
        };
        let window = |a: &[f64; 5], first: usize| std::array::from_fn(|j| a[first + j]);
        let (l, r) = (
            smooth_axial_weights(1.0, &left),
            smooth_axial_weights(0.0, &right),
        );
        for k in 0..3 {
            let from_left = field(&l[k], window(&u, 0), window(&w, 0), window(&s, 0));
            let from_right = field(&r[k], window(&u, 1), window(&w, 1), window(&s, 1));
            assert!((from_left.0 - from_right.0).abs() < 1e-12, "axial f^({k})");
            // The bending cubics: C1.
            if k < 2 {
                assert!(
                    (from_left.1 - from_right.1).abs() < 1e-12,
                    "bending f^({k})"
                );
            }
        }
    }

    #[test]
    fn both_interpolations_are_exact_for_their_polynomials() {
        // Nodes at x = -0.5, 0, 0.4, 0.7; the element from 0 to 0.4. A cubic in bending and a
        // quadratic along the axis on equal elements.
        let x = [-0.5, 0.0, 0.4, 0.7];
        let (w, dw, ddw) = (
            |x: f64| 0.2 - 0.3 * x + 1.1 * x * x - 0.8 * x.powi(3),
            |x: f64| -0.3 + 2.2 * x - 2.4 * x * x,
            |x: f64| 2.2 - 4.8 * x,
        );
        let nodes = |f: &dyn Fn(f64) -> f64| std::array::from_fn(|j| f(x[j]));
        let equal = Neighbourhood {
            before: Some(0.4),
            length: 0.4,
            after: Some(0.4),
        };
        let xe = [-0.4, 0.0, 0.4, 0.8];
        let (u, du, ddu) = (
            |x: f64| 0.1 + 0.5 * x - 0.9 * x * x,
            |x: f64| 0.5 - 1.8 * x,
            |_: f64| -1.8,
        );
        let u_nodes = std::array::from_fn(|j| u(xe[j]));
        for xi in [0.0, 0.21, 0.5, 0.83, 1.0] {
            let at = 0.4 * xi;
            let bending = smooth_axial_weights(xi, &NEIGHBOURS);
            let axial = smooth_axial_weights(xi, &equal);
            for (k, (wk, uk)) in [(w(at), u(at)), (dw(at), du(at)), (ddw(at), ddu(at))]
                .into_iter()
                .enumerate()
            {
                let (_, bent) = field(&bending[k], [0.0; 4], nodes(&w), nodes(&dw));
                let (along, _) = field(&axial[k], u_nodes, [0.0; 4], [0.0; 4]);
                assert!((bent - wk).abs() < 1e-11, "w^({k}) at xi = {xi}");
                assert!((along - uk).abs() < 1e-11, "u^({k}) at xi = {xi}");
            }
            // The element's own: linear fields along the axis, cubics in bending.
            let own = element_weights(xi, 0.4);
            let (along, bent) = field(&own[0], nodes(&|x| 0.3 - 2.0 * x), nodes(&w), nodes(&dw));
            assert!((along - (0.3 - 2.0 * at)).abs() < 1e-12);
            assert!((bent - w(at)).abs() < 1e-12);
        }
    }

    #[test]
    fn at_the_lines_ends_no_neighbour_is_reached() {
        let alone = Neighbourhood {
            before: None,
            length: 0.4,
            after: None,
        };
        for xi in [0.0, 0.3, 1.0] {
            for k in smooth_axial_weights(xi, &alone) {
                assert_eq!([k.axial[0], k.axial[3]], [0.0; 2]);
                assert_eq!([k.transverse[0], k.transverse[3]], [0.0; 2]);
                assert_eq!([k.slope[0], k.slope[3]], [0.0; 2]);
            }
        }
    }
}
