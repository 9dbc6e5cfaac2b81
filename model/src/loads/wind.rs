//! The in-service wind on the frame's members (docs/operating-events.md): per unit length of a
//! member the drag w = 0.5 rho C_d b |u_n| u_n, u_n the wind relative to the member normal to
//! its axis (the flow along a member exerts no drag on its width), lumped as w L / 2 at each
//! end node, held over an internal step at its start value.

use nalgebra::Vector3;

use crate::structure::frame::{Dof, Frame};

/// A member as the wind sees it: its length, axis and the free DOFs of its ends' translations.
#[derive(Clone, Debug)]
struct Member {
    length: f64,
    axis: Vector3<f64>,
    ends: [[Option<usize>; 3]; 2],
}

/// The frame's members in the wind.
#[derive(Clone, Debug, Default)]
pub struct WindMembers {
    members: Vec<Member>,
}

/// The wind's load on the frame held over a step: the free DOFs' nodal forces and the total
/// force along Y (free and supported ends: what the gantry feels) and on the supports.
#[derive(Clone, Debug, Default)]
pub struct MemberLoad {
    pub free: Vec<f64>,
    pub total: Vector3<f64>,
    pub on_supports: Vector3<f64>,
}

impl WindMembers {
    /// The members of `frame`.
    pub fn new(frame: &Frame) -> Self {
        let translations = [Dof::Ux, Dof::Uy, Dof::Uz];
        let members = frame
            .elements
            .iter()
            .map(|e| {
                let [a, b] = e.nodes;
                let along = frame.nodes[b] - frame.nodes[a];
                let end = |node: usize| {
                    translations.map(|d| frame.free_index(Frame::global_dof(node, d)))
                };
                Member {
                    length: along.norm(),
                    axis: along.normalize(),
                    ends: [end(a), end(b)],
                }
            })
            .collect();
        Self { members }
    }

    /// The load of the wind `wind` (ground frame) with drag factor `factor` = 0.5 rho C_d b on
    /// a frame moving at `q_d` (relative to the gantry) with the gantry at `v_g` along Y.
    pub fn load(
        &self,
        wind: &Vector3<f64>,
        factor: f64,
        q_d: &[f64],
        v_g: f64,
        out: &mut MemberLoad,
    ) {
        out.free.clear();
        out.free.resize(q_d.len(), 0.0);
        out.total = Vector3::zeros();
        out.on_supports = Vector3::zeros();
        let velocity = |dofs: &[Option<usize>; 3]| {
            Vector3::from_fn(|k, _| dofs[k].map_or(0.0, |i| q_d[i])) + Vector3::new(0.0, v_g, 0.0)
        };
        for m in &self.members {
            let v = 0.5 * (velocity(&m.ends[0]) + velocity(&m.ends[1]));
            let u = wind - v;
            let normal = u - m.axis * m.axis.dot(&u);
            let force = 0.5 * m.length * factor * normal.norm() * normal;
            for end in &m.ends {
                for (k, dof) in end.iter().enumerate() {
                    match dof {
                        Some(i) => out.free[*i] += force[k],
                        None => out.on_supports[k] += force[k],
                    }
                }
            }
            out.total += 2.0 * force;
        }
    }
}
