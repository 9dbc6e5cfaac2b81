//! The two-node, 12-DOF Euler–Bernoulli space-frame element.
//!
//! Local DOF order per node: u, v, w (translations along local x, y, z) and
//! theta_x, theta_y, theta_z. Local x runs from node a to node b; local z is the member's
//! reference direction made orthogonal to x (the in-plane bending direction), local y = z × x.
//! Bending in the x–z plane (deflection w, slope dw/dx = -theta_y) uses the in-plane inertia,
//! bending in the x–y plane (deflection v, slope dv/dx = +theta_z) the out-of-plane inertia.
//! Stiffness: Przemieniecki (1968), McGuire & Gallagher (1979); consistent mass: Przemieniecki,
//! torsional inertia rho (I_in + I_out) l (docs/specification.md §2), rotary inertia of bending neglected.

use nalgebra::{Matrix3, SMatrix, Vector3};

use crate::structure::section::{Material, Section};

/// A 12 x 12 element matrix.
pub type ElementMatrix = SMatrix<f64, 12, 12>;

/// Geometry and properties of one space-frame element.
#[derive(Clone, Copy, Debug)]
pub struct SpaceFrameElement {
    /// Length l \[m\].
    pub length: f64,
    /// Rows are the local x, y, z axes in global coordinates.
    pub rotation: Matrix3<f64>,
    pub material: Material,
    pub section: Section,
}

impl SpaceFrameElement {
    /// Element from its end points and the reference direction that fixes the in-plane axis.
    ///
    /// Returns `None` when the element has zero length or the reference direction is parallel to it.
    pub fn new(
        start: Vector3<f64>,
        end: Vector3<f64>,
        reference: Vector3<f64>,
        material: Material,
        section: Section,
    ) -> Option<Self> {
        let axis = end - start;
        let length = axis.norm();
        if !(length > 0.0 && length.is_finite()) {
            return None;
        }
        let x = axis / length;
        let z_raw = reference - x * x.dot(&reference);
        let z_norm = z_raw.norm();
        if z_norm < 1e-9 * reference.norm().max(f64::MIN_POSITIVE) || z_norm == 0.0 {
            return None;
        }
        let z = z_raw / z_norm;
        let y = z.cross(&x);
        let rotation = Matrix3::from_rows(&[x.transpose(), y.transpose(), z.transpose()]);
        Some(Self {
            length,
            rotation,
            material,
            section,
        })
    }

    /// Local stiffness matrix (Przemieniecki, eq. 5.116).
    pub fn local_stiffness(&self) -> ElementMatrix {
        let l = self.length;
        let e = self.material.youngs_modulus;
        let g = self.material.shear_modulus();
        let s = &self.section;
        let mut k = ElementMatrix::zeros();

        let axial = e * s.area / l;
        let torsion = g * s.torsion_constant / l;
        k[(0, 0)] = axial;
        k[(0, 6)] = -axial;
        k[(6, 6)] = axial;
        k[(3, 3)] = torsion;
        k[(3, 9)] = -torsion;
        k[(9, 9)] = torsion;

        // Bending in x–y (v, theta_z): out-of-plane inertia.
        let ei = e * s.inertia_out_of_plane;
        k[(1, 1)] = 12.0 * ei / l.powi(3);
        k[(1, 5)] = 6.0 * ei / l.powi(2);
        k[(1, 7)] = -12.0 * ei / l.powi(3);
        k[(1, 11)] = 6.0 * ei / l.powi(2);
        k[(5, 5)] = 4.0 * ei / l;
        k[(5, 7)] = -6.0 * ei / l.powi(2);
        k[(5, 11)] = 2.0 * ei / l;
        k[(7, 7)] = 12.0 * ei / l.powi(3);
        k[(7, 11)] = -6.0 * ei / l.powi(2);
        k[(11, 11)] = 4.0 * ei / l;

        // Bending in x–z (w, theta_y): in-plane inertia; dw/dx = -theta_y flips the couplings.
        let ei = e * s.inertia_in_plane;
        k[(2, 2)] = 12.0 * ei / l.powi(3);
        k[(2, 4)] = -6.0 * ei / l.powi(2);
        k[(2, 8)] = -12.0 * ei / l.powi(3);
        k[(2, 10)] = -6.0 * ei / l.powi(2);
        k[(4, 4)] = 4.0 * ei / l;
        k[(4, 8)] = 6.0 * ei / l.powi(2);
        k[(4, 10)] = 2.0 * ei / l;
        k[(8, 8)] = 12.0 * ei / l.powi(3);
        k[(8, 10)] = 6.0 * ei / l.powi(2);
        k[(10, 10)] = 4.0 * ei / l;

        symmetrise_upper(&mut k);
        k
    }

    /// Local consistent mass matrix (Przemieniecki, eq. 11.41 without rotary inertia).
    pub fn local_mass(&self) -> ElementMatrix {
        let l = self.length;
        let rho = self.material.density;
        let s = &self.section;
        let m0 = rho * s.area * l / 420.0;
        let mut m = ElementMatrix::zeros();

        m[(0, 0)] = 140.0 * m0;
        m[(0, 6)] = 70.0 * m0;
        m[(6, 6)] = 140.0 * m0;

        let torsion = rho * s.polar_inertia() * l;
        m[(3, 3)] = torsion / 3.0;
        m[(3, 9)] = torsion / 6.0;
        m[(9, 9)] = torsion / 3.0;

        // x–y plane (v, theta_z).
        m[(1, 1)] = 156.0 * m0;
        m[(1, 5)] = 22.0 * l * m0;
        m[(1, 7)] = 54.0 * m0;
        m[(1, 11)] = -13.0 * l * m0;
        m[(5, 5)] = 4.0 * l * l * m0;
        m[(5, 7)] = 13.0 * l * m0;
        m[(5, 11)] = -3.0 * l * l * m0;
        m[(7, 7)] = 156.0 * m0;
        m[(7, 11)] = -22.0 * l * m0;
        m[(11, 11)] = 4.0 * l * l * m0;

        // x–z plane (w, theta_y).
        m[(2, 2)] = 156.0 * m0;
        m[(2, 4)] = -22.0 * l * m0;
        m[(2, 8)] = 54.0 * m0;
        m[(2, 10)] = 13.0 * l * m0;
        m[(4, 4)] = 4.0 * l * l * m0;
        m[(4, 8)] = -13.0 * l * m0;
        m[(4, 10)] = -3.0 * l * l * m0;
        m[(8, 8)] = 156.0 * m0;
        m[(8, 10)] = 22.0 * l * m0;
        m[(10, 10)] = 4.0 * l * l * m0;

        symmetrise_upper(&mut m);
        m
    }

    /// The 12 x 12 transformation T (global to local DOFs), four copies of the rotation.
    pub fn transformation(&self) -> ElementMatrix {
        let mut t = ElementMatrix::zeros();
        for block in 0..4 {
            t.fixed_view_mut::<3, 3>(3 * block, 3 * block)
                .copy_from(&self.rotation);
        }
        t
    }

    /// Global stiffness T^T k T.
    pub fn global_stiffness(&self) -> ElementMatrix {
        let t = self.transformation();
        t.transpose() * self.local_stiffness() * t
    }

    /// Global consistent mass T^T m T.
    pub fn global_mass(&self) -> ElementMatrix {
        let t = self.transformation();
        t.transpose() * self.local_mass() * t
    }
}

/// Copies the upper triangle onto the lower one.
fn symmetrise_upper(a: &mut ElementMatrix) {
    for i in 0..12 {
        for j in 0..i {
            a[(i, j)] = a[(j, i)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inclined_element() -> SpaceFrameElement {
        SpaceFrameElement::new(
            Vector3::new(0.3, -0.2, 1.0),
            Vector3::new(1.5, 0.7, 2.1),
            Vector3::new(0.0, 0.0, 1.0),
            Material::STEEL,
            Section::IPE_300,
        )
        .unwrap()
    }

    /// Rigid-body motions of the element: three translations, three small rotations about the
    /// start node (translation of node b = omega x (x_b - x_a)).
    fn rigid_body_modes(e: &SpaceFrameElement) -> Vec<SMatrix<f64, 12, 1>> {
        let arm = e.rotation.row(0).transpose() * e.length;
        let mut modes = Vec::new();
        for i in 0..3 {
            let mut d = SMatrix::<f64, 12, 1>::zeros();
            d[i] = 1.0;
            d[6 + i] = 1.0;
            modes.push(d);
        }
        for i in 0..3 {
            let mut omega = Vector3::zeros();
            omega[i] = 1.0;
            let tb = omega.cross(&arm);
            let mut d = SMatrix::<f64, 12, 1>::zeros();
            d.fixed_rows_mut::<3>(3).copy_from(&omega);
            d.fixed_rows_mut::<3>(6).copy_from(&tb);
            d.fixed_rows_mut::<3>(9).copy_from(&omega);
            modes.push(d);
        }
        modes
    }

    #[test]
    fn rigid_body_motions_are_stress_free() {
        let e = inclined_element();
        let k = e.global_stiffness();
        let scale = k.abs().max();
        for d in rigid_body_modes(&e) {
            let f = k * d;
            assert!(
                f.abs().max() < 1e-9 * scale,
                "rigid motion loads the element: {f}"
            );
        }
    }

    #[test]
    fn consistent_mass_carries_the_element_mass_in_every_translation() {
        // A unit rigid translation has kinetic-energy mass d^T M d = rho A l.
        let e = inclined_element();
        let m = e.global_mass();
        let mass = e.material.density * e.section.area * e.length;
        for d in rigid_body_modes(&e).iter().take(3) {
            let md = (d.transpose() * m * d)[(0, 0)];
            assert!((md - mass).abs() < 1e-12 * mass, "{md} vs {mass}");
        }
    }

    #[test]
    fn torsional_inertia_uses_the_polar_moment_not_j() {
        let e = inclined_element();
        let m = e.local_mass();
        let expected = e.material.density * Section::IPE_300.polar_inertia() * e.length / 3.0;
        assert!((m[(3, 3)] - expected).abs() < 1e-15 * expected);
    }

    #[test]
    fn element_matrices_are_symmetric_and_mass_is_positive_definite() {
        let e = inclined_element();
        let k = e.global_stiffness();
        let m = e.global_mass();
        assert!((k - k.transpose()).abs().max() < 1e-6);
        assert!((m - m.transpose()).abs().max() < 1e-12);
        assert!(m.cholesky().is_some());
        let eig = k.symmetric_eigenvalues();
        let kmax = eig.max();
        // Six zero-energy modes, six positive.
        let positive = eig.iter().filter(|&&l| l > 1e-9 * kmax).count();
        let negative = eig.iter().filter(|&&l| l < -1e-9 * kmax).count();
        assert_eq!((positive, negative), (6, 0));
    }

    #[test]
    fn axial_coupling_has_the_correct_sign() {
        // docs/specification.md §2: the paper's k(1,7) misprint; the standard matrix has -EA/l.
        let e = inclined_element();
        let k = e.local_stiffness();
        let ea_l = e.material.youngs_modulus * e.section.area / e.length;
        assert_eq!(k[(0, 6)], -ea_l);
        assert_eq!(k[(6, 0)], -ea_l);
    }

    #[test]
    fn parallel_reference_direction_is_rejected() {
        let e = SpaceFrameElement::new(
            Vector3::zeros(),
            Vector3::new(0.0, 0.0, 2.0),
            Vector3::new(0.0, 0.0, 1.0),
            Material::STEEL,
            Section::UPN_200,
        );
        assert!(e.is_none());
    }
}
