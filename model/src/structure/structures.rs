//! Ready-made structures: the crane's portal frame (docs/specification.md §2) and the textbook beams the
//! verification tests check against closed-form solutions.

use crate::names;
use crate::variables::{max, start};
use nalgebra::Vector3;

use crate::error::{check_positive, ModelError};
use crate::structure::frame::{Dof, Frame, FrameBuilder};
use crate::structure::section::{Material, Section};

/// Most elements a single member may be divided into (bounds memory and setup time).
pub const MAX_ELEMENTS_PER_MEMBER: usize = max::FRAME_N_TOP as usize;
const _: () = assert!(
    max::FRAME_N_TOP == max::FRAME_N_LEG,
    "one bound for every member"
);

/// Most elements of the whole portal, frame.nTop + 2 frame.nLeg (60 000 DOFs at most).
pub const MAX_ELEMENTS: usize = 10_000;

/// Parameters of the portal frame: geometry, mesh, material, sections, planar switch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PortalParameters {
    /// Top beam length L \[m\] (`frame.L`).
    pub span: f64,
    /// Column height H \[m\] (`frame.H`).
    pub height: f64,
    /// Elements on the top beam (`frame.nTop`).
    pub top_elements: usize,
    /// Elements on each column (`frame.nLeg`).
    pub leg_elements: usize,
    pub material: Material,
    /// Top beam: in-plane = vertical bending, out-of-plane = lateral.
    pub top_beam: Section,
    /// Columns: in-plane = sway along X, out-of-plane = sway along Y.
    pub legs: Section,
    /// Restrain out-of-plane DOFs (`options.planar`).
    pub planar: bool,
}

impl Default for PortalParameters {
    /// The model description's start values (the paper's steel IPE 300 on UPN 200 columns).
    fn default() -> Self {
        Self {
            span: start::FRAME_L,
            height: start::FRAME_H,
            top_elements: start::FRAME_N_TOP as usize,
            leg_elements: start::FRAME_N_LEG as usize,
            material: Material {
                youngs_modulus: start::MATERIAL_E,
                density: start::MATERIAL_RHO,
                poisson_ratio: start::MATERIAL_NU,
            },
            top_beam: Section {
                area: start::TOP_BEAM_A,
                inertia_in_plane: start::TOP_BEAM_IVERTICAL,
                inertia_out_of_plane: start::TOP_BEAM_ILATERAL,
                torsion_constant: start::TOP_BEAM_J,
                depth: start::TOP_BEAM_H,
                width: start::TOP_BEAM_B,
            },
            legs: Section {
                area: start::LEGS_A,
                inertia_in_plane: start::LEGS_IIN_PLANE,
                inertia_out_of_plane: start::LEGS_IOUT_OF_PLANE,
                torsion_constant: start::LEGS_J,
                depth: start::LEGS_H,
                width: start::LEGS_B,
            },
            planar: start::OPTIONS_PLANAR,
        }
    }
}

/// The portal frame with the landmarks the crane model needs.
#[derive(Clone, Debug)]
pub struct PortalFrame {
    pub frame: Frame,
    /// Elements of the top beam from the left corner (s = 0) to the right (s = L).
    pub top_beam: Vec<usize>,
    /// Base nodes, left and right.
    pub bases: [usize; 2],
    /// Corner nodes, left and right.
    pub corners: [usize; 2],
}

impl PortalParameters {
    /// Checks every parameter, naming the public variable of a bad one.
    pub fn validate(&self) -> Result<(), ModelError> {
        check_positive(names::FRAME_L, self.span)?;
        check_positive(names::FRAME_H, self.height)?;
        check_count(names::FRAME_N_TOP, self.top_elements)?;
        check_count(names::FRAME_N_LEG, self.leg_elements)?;
        let total = self.top_elements + 2 * self.leg_elements;
        if total > MAX_ELEMENTS {
            return Err(ModelError::parameter(
                "frame.nTop + 2 frame.nLeg",
                total,
                format!(
                    "at most {MAX_ELEMENTS} elements in the whole frame (frame.nTop = {} on the \
                     top beam, frame.nLeg = {} on each column)",
                    self.top_elements, self.leg_elements
                ),
            ));
        }
        self.material.validate("material")?;
        self.top_beam.validate([
            names::TOP_BEAM_A,
            names::TOP_BEAM_IVERTICAL,
            names::TOP_BEAM_ILATERAL,
            names::TOP_BEAM_J,
            names::TOP_BEAM_H,
            names::TOP_BEAM_B,
        ])?;
        self.legs.validate([
            names::LEGS_A,
            names::LEGS_IIN_PLANE,
            names::LEGS_IOUT_OF_PLANE,
            names::LEGS_J,
            names::LEGS_H,
            names::LEGS_B,
        ])
    }

    /// Builds the frame numbered along it: left base up, across the top, right column down.
    pub fn build(&self) -> Result<PortalFrame, ModelError> {
        self.validate()?;
        let (l, h) = (self.span, self.height);
        let mut b = FrameBuilder::new();
        // Frame plane X–Z: the columns bend in plane towards X, the beam towards Z.
        let (x, z) = (Vector3::x(), Vector3::z());
        let (m, n_leg, n_top) = (self.material, self.leg_elements, self.top_elements);
        let base_left = b.add_node(Vector3::zeros());
        let left = b.line_to(base_left, Vector3::new(0.0, 0.0, h), n_leg, x, m, self.legs)?;
        let corner_left = *left.last().expect("member has nodes");
        let first_top = b.element_count();
        let top = b.line_to(
            corner_left,
            Vector3::new(l, 0.0, h),
            n_top,
            z,
            m,
            self.top_beam,
        )?;
        let corner_right = *top.last().expect("member has nodes");
        let right = b.line_to(
            corner_right,
            Vector3::new(l, 0.0, 0.0),
            n_leg,
            x,
            m,
            self.legs,
        )?;
        let base_right = *right.last().expect("member has nodes");
        b.clamp(base_left).clamp(base_right).planar(self.planar);
        Ok(PortalFrame {
            frame: b.build()?,
            top_beam: (first_top..first_top + n_top).collect(),
            bases: [base_left, base_right],
            corners: [corner_left, corner_right],
        })
    }
}

fn check_count(name: &str, n: usize) -> Result<(), ModelError> {
    if (1..=MAX_ELEMENTS_PER_MEMBER).contains(&n) {
        Ok(())
    } else {
        Err(ModelError::parameter(
            name,
            n,
            format!("an integer from 1 to {MAX_ELEMENTS_PER_MEMBER}"),
        ))
    }
}

/// End conditions of a straight test beam.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BeamSupports {
    /// Pinned at x = 0 (axially fixed too) and on a roller at x = L.
    SimplySupported,
    /// Both ends clamped.
    ClampedClamped,
    /// Clamped at x = 0, free at x = L.
    Cantilever,
}

/// A straight beam along X of length `length` in `elements` equal elements, its in-plane
/// (vertical) bending in X–Z. With `planar` the out-of-plane DOFs are restrained.
pub fn straight_beam(
    length: f64,
    elements: usize,
    material: Material,
    section: Section,
    supports: BeamSupports,
    planar: bool,
) -> Result<(Frame, Vec<usize>), ModelError> {
    let mut b = FrameBuilder::new();
    let a = b.add_node(Vector3::zeros());
    let nodes = b.line_to(
        a,
        Vector3::new(length, 0.0, 0.0),
        elements,
        Vector3::z(),
        material,
        section,
    )?;
    let e = *nodes.last().expect("member has nodes");
    match supports {
        BeamSupports::SimplySupported => {
            // Torsion held at one end so the 3D beam is not a mechanism.
            b.restrain(a, &[Dof::Ux, Dof::Uy, Dof::Uz, Dof::RotX]);
            b.restrain(e, &[Dof::Uy, Dof::Uz]);
        }
        BeamSupports::ClampedClamped => {
            b.clamp(a).clamp(e);
        }
        BeamSupports::Cantilever => {
            b.clamp(a);
        }
    }
    b.planar(planar);
    Ok((b.build()?, (0..elements).collect()))
}
