//! Material and cross-section properties of the frame members.
//!
//! Bending inertias are named by the plane the member bends in, never by local axis
//! letters: `in_plane` is bending in the plane spanned by the member axis and the member's
//! reference direction (for the gantry: the frame plane X–Z, i.e. vertical bending of the top
//! beam and sway along X of the columns), `out_of_plane` is bending perpendicular to it.

use crate::error::{check_positive, ModelError};

/// Isotropic linear-elastic material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Young's modulus E \[Pa\].
    pub youngs_modulus: f64,
    /// Density rho [kg/m^3].
    pub density: f64,
    /// Poisson's ratio nu [-].
    pub poisson_ratio: f64,
}

impl Material {
    /// Structural steel as in docs/specification.md §2.
    pub const STEEL: Material = Material {
        youngs_modulus: 2.06e11,
        density: 7820.0,
        poisson_ratio: 0.3,
    };

    /// Shear modulus G = E / (2 (1 + nu)).
    pub fn shear_modulus(&self) -> f64 {
        self.youngs_modulus / (2.0 * (1.0 + self.poisson_ratio))
    }

    /// Checks that every property is physical; `prefix` names the variable group.
    pub fn validate(&self, prefix: &str) -> Result<(), ModelError> {
        check_positive(&format!("{prefix}.E"), self.youngs_modulus)?;
        check_positive(&format!("{prefix}.rho"), self.density)?;
        let nu = self.poisson_ratio;
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(ModelError::parameter(
                format!("{prefix}.nu"),
                nu,
                "a finite value in (-1, 0.5)",
            ));
        }
        Ok(())
    }
}

/// Cross-section of a prismatic member.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    /// Area A [m^2].
    pub area: f64,
    /// Second moment of area for bending in the member's reference plane [m^4].
    pub inertia_in_plane: f64,
    /// Second moment of area for bending out of the reference plane [m^4].
    pub inertia_out_of_plane: f64,
    /// St Venant torsion constant J [m^4].
    pub torsion_constant: f64,
    /// Depth in the reference plane h \[m\] (extreme fibre at h/2, for stresses).
    pub depth: f64,
    /// Width out of the reference plane b \[m\].
    pub width: f64,
}

impl Section {
    /// IPE 300 with its strong axis vertical: the default top beam (docs/specification.md §2).
    pub const IPE_300: Section = Section {
        area: 53.8e-4,
        inertia_in_plane: 8.356e-5,
        inertia_out_of_plane: 6.038e-6,
        torsion_constant: 2.012e-7,
        depth: 0.300,
        width: 0.150,
    };

    /// UPN 200 with its strong axis in the frame plane: the default columns (docs/specification.md §2).
    pub const UPN_200: Section = Section {
        area: 32.2e-4,
        inertia_in_plane: 1.910e-5,
        inertia_out_of_plane: 1.480e-6,
        torsion_constant: 1.190e-7,
        depth: 0.200,
        width: 0.075,
    };

    /// Polar moment for torsional inertia, I_in + I_out (docs/specification.md §2: not J).
    pub fn polar_inertia(&self) -> f64 {
        self.inertia_in_plane + self.inertia_out_of_plane
    }

    /// Checks every property; `names` gives the public names (A, in-plane I, out-of-plane I,
    /// J, h, b) so that the message names the variable the user set.
    pub fn validate(&self, names: [&str; 6]) -> Result<(), ModelError> {
        let values = [
            self.area,
            self.inertia_in_plane,
            self.inertia_out_of_plane,
            self.torsion_constant,
            self.depth,
            self.width,
        ];
        for (name, value) in names.iter().zip(values) {
            check_positive(name, value)?;
        }
        Ok(())
    }
}
