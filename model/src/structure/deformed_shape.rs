//! The frame's deformed shape at fixed stations, for viewers: the displacement field of the
//! elements (their Hermite shape functions, the same that carry the trolley's contact) read at
//! points that do not depend on the mesh, so that a fixed list of FMU outputs (`frame.ux[k]`,
//! `frame.uy[k]`, `frame.uz[k]`) describes the shape for any `frame.nTop` and `frame.nLeg`.
//!
//! The stations divide the left column into [`LEG_SEGMENTS`] equal parts from its base up, the
//! top beam into [`TOP_SEGMENTS`] from the left corner, the right column into [`LEG_SEGMENTS`]
//! from its corner down: [`STATIONS`] points, numbered in that order, the two corners shared.
//! With the default mesh (30 and 20 elements) they are the nodes, and the outputs are the
//! nodal translations themselves. A polyline through them is the frame (docs/model.md,
//! "Deformed shape").

use nalgebra::Vector3;

use crate::error::ModelError;
use crate::moving_contact::contact::{BeamLine, Travel};
use crate::moving_contact::point::PointShape;
use crate::structure::frame::Frame;

/// Equal parts of each column between stations.
pub const LEG_SEGMENTS: usize = 20;
/// Equal parts of the top beam between stations.
pub const TOP_SEGMENTS: usize = 30;
/// Number of stations: both columns and the top beam, the corners counted once.
pub const STATIONS: usize = 2 * LEG_SEGMENTS + TOP_SEGMENTS + 1;

/// Where each station lies and its shape functions there.
#[derive(Clone, Debug)]
pub struct DeformedShape {
    /// Undeformed position of each station.
    positions: Vec<Vector3<f64>>,
    /// The displacement's shape matrix N at each station: u = N q (fixed, so computed once).
    shapes: Vec<PointShape>,
}

impl DeformedShape {
    /// The stations of a portal frame numbered left base up, across the top, right column
    /// down, its top beam being elements `top` (the columns are the elements before and after);
    /// `None` for a frame without both columns (the test beams of the model's own tests).
    pub fn new(frame: &Frame, top: &[usize]) -> Result<Option<Self>, ModelError> {
        let (first, last) = match (top.first(), top.last()) {
            (Some(&f), Some(&l)) => (f, l),
            _ => return Err(ModelError::parameter("top beam", "empty", "elements")),
        };
        let left: Vec<usize> = (0..first).collect();
        let right: Vec<usize> = (last + 1..frame.elements.len()).collect();
        if left.is_empty() || right.is_empty() {
            return Ok(None);
        }
        let members = [
            BeamLine::new(frame, &left)?,
            BeamLine::new(frame, top)?,
            BeamLine::new(frame, &right)?,
        ];
        let along = |member: usize, segments: usize, j: usize| {
            (
                member,
                members[member].length() * j as f64 / segments as f64,
            )
        };
        let stations: Vec<(usize, f64)> = (0..=LEG_SEGMENTS)
            .map(|j| along(0, LEG_SEGMENTS, j))
            .chain((1..=TOP_SEGMENTS).map(|j| along(1, TOP_SEGMENTS, j)))
            .chain((1..=LEG_SEGMENTS).map(|j| along(2, LEG_SEGMENTS, j)))
            .collect();
        // The element ahead at a node: the field is continuous across it, so either would do.
        let shapes = stations
            .iter()
            .map(|&(m, s)| members[m].contact_point(s, Travel::Forward).shape)
            .collect();
        let positions = stations
            .iter()
            .map(|&(m, s)| members[m].position(s))
            .collect();
        Ok(Some(Self { positions, shapes }))
    }

    /// Undeformed position of station `k` (0-based) \[m\].
    pub fn position(&self, k: usize) -> Vector3<f64> {
        self.positions[k]
    }

    /// Displacement of station `k` (0-based) for the free-DOF displacements `q` \[m\]: the
    /// element field there.
    pub fn displacement(&self, k: usize, q: &[f64]) -> Vector3<f64> {
        self.shapes[k].interpolate(q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::structure::structures::PortalParameters;

    #[test]
    fn stations_of_the_default_mesh_are_its_nodes_in_frame_order() {
        let portal = PortalParameters::default().build().unwrap();
        let shape = DeformedShape::new(&portal.frame, &portal.top_beam)
            .unwrap()
            .unwrap();
        assert_eq!(portal.frame.node_count(), STATIONS);
        for k in 0..STATIONS {
            let node = portal.frame.nodes[k];
            assert!((shape.position(k) - node).norm() < 1e-12, "station {k}");
        }
    }

    #[test]
    fn stations_do_not_depend_on_the_mesh() {
        let mut p = PortalParameters::default();
        let coarse = PortalParameters {
            top_elements: 7,
            leg_elements: 3,
            ..p
        };
        p.top_elements = 45;
        for params in [coarse, p] {
            let portal = params.build().unwrap();
            let shape = DeformedShape::new(&portal.frame, &portal.top_beam)
                .unwrap()
                .unwrap();
            assert!((shape.position(0) - Vector3::zeros()).norm() < 1e-12);
            assert!((shape.position(LEG_SEGMENTS) - Vector3::new(0.0, 0.0, 6.0)).norm() < 1e-12);
            let mid = LEG_SEGMENTS + TOP_SEGMENTS / 2;
            assert!((shape.position(mid) - Vector3::new(6.0, 0.0, 6.0)).norm() < 1e-12);
            assert!((shape.position(STATIONS - 1) - Vector3::new(12.0, 0.0, 0.0)).norm() < 1e-12);
        }
    }
}
