//! The frame as a finite-element domain: nodes, elements, supports and DOF numbering.
//!
//! Nodes are numbered in the order they are created, so a frame built along its members
//! (left column up, beam across, right column down) keeps the stiffness matrix banded.

use nalgebra::Vector3;

use crate::error::ModelError;
use crate::structure::element::SpaceFrameElement;
use crate::structure::section::{Material, Section};

/// DOFs per node: u_X, u_Y, u_Z, theta_X, theta_Y, theta_Z (global axes).
pub const DOFS_PER_NODE: usize = 6;

/// Global DOF directions at a node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dof {
    Ux = 0,
    Uy = 1,
    Uz = 2,
    RotX = 3,
    RotY = 4,
    RotZ = 5,
}

impl Dof {
    pub const ALL: [Dof; 6] = [Dof::Ux, Dof::Uy, Dof::Uz, Dof::RotX, Dof::RotY, Dof::RotZ];
    /// The DOFs that the planar (X–Z) switch restrains at every node.
    pub const OUT_OF_PLANE: [Dof; 3] = [Dof::Uy, Dof::RotX, Dof::RotZ];
}

/// One element with the nodes it connects.
#[derive(Clone, Copy, Debug)]
pub struct FrameElement {
    pub nodes: [usize; 2],
    pub element: SpaceFrameElement,
}

/// A finished frame: geometry, elements, supports and the free-DOF numbering.
#[derive(Clone, Debug)]
pub struct Frame {
    pub nodes: Vec<Vector3<f64>>,
    pub elements: Vec<FrameElement>,
    /// For each global DOF (node * 6 + dof), its index among the free DOFs.
    free_index: Vec<Option<usize>>,
    /// Global DOF of each free DOF.
    free_dofs: Vec<usize>,
    /// Global DOFs that are restrained, in increasing order.
    restrained_dofs: Vec<usize>,
}

impl Frame {
    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Number of global DOFs (free and restrained).
    pub fn dof_count(&self) -> usize {
        self.nodes.len() * DOFS_PER_NODE
    }

    /// Number of free DOFs (the size of the equations of motion).
    pub fn free_dof_count(&self) -> usize {
        self.free_dofs.len()
    }

    /// Global DOF number of a node's DOF.
    pub fn global_dof(node: usize, dof: Dof) -> usize {
        node * DOFS_PER_NODE + dof as usize
    }

    /// Index of a global DOF among the free DOFs, `None` if restrained.
    pub fn free_index(&self, global_dof: usize) -> Option<usize> {
        self.free_index[global_dof]
    }

    /// Global DOF of each free DOF.
    pub fn free_dofs(&self) -> &[usize] {
        &self.free_dofs
    }

    /// Restrained global DOFs, increasing.
    pub fn restrained_dofs(&self) -> &[usize] {
        &self.restrained_dofs
    }

    /// The 12 global DOFs of an element, node a then node b.
    pub fn element_dofs(&self, element: usize) -> [usize; 12] {
        let [a, b] = self.elements[element].nodes;
        std::array::from_fn(|i| {
            let node = if i < 6 { a } else { b };
            node * DOFS_PER_NODE + i % 6
        })
    }

    /// Free-DOF vector of a rigid unit translation along global axis `axis` (0 X, 1 Y, 2 Z):
    /// the free part r_f of the influence vector r of docs/specification.md §2.
    pub fn translation_influence(&self, axis: usize) -> Vec<f64> {
        self.free_dofs
            .iter()
            .map(|d| if d % DOFS_PER_NODE == axis { 1.0 } else { 0.0 })
            .collect()
    }
}

/// Builds a [`Frame`] member by member.
#[derive(Clone, Debug, Default)]
pub struct FrameBuilder {
    nodes: Vec<Vector3<f64>>,
    elements: Vec<FrameElement>,
    restrained: Vec<bool>,
    planar: bool,
}

impl FrameBuilder {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a node and returns its number.
    pub fn add_node(&mut self, position: Vector3<f64>) -> usize {
        self.nodes.push(position);
        self.restrained
            .extend(std::iter::repeat_n(false, DOFS_PER_NODE));
        self.nodes.len() - 1
    }

    /// Position of a node.
    pub fn node(&self, node: usize) -> Vector3<f64> {
        self.nodes[node]
    }

    /// Number of elements added so far (the index the next element gets).
    pub fn element_count(&self) -> usize {
        self.elements.len()
    }

    /// Adds a straight member from node `start` to a new node at `end`, divided into
    /// `divisions` equal elements; the new nodes are numbered in order along the member, so a
    /// frame built member after member keeps a banded stiffness matrix. Returns the member's
    /// nodes, start and end included. `reference` fixes the in-plane bending direction.
    pub fn line_to(
        &mut self,
        start: usize,
        end: Vector3<f64>,
        divisions: usize,
        reference: Vector3<f64>,
        material: Material,
        section: Section,
    ) -> Result<Vec<usize>, ModelError> {
        if divisions == 0 {
            return Err(ModelError::parameter("divisions", 0, "at least 1 element"));
        }
        let a = self.nodes[start];
        let mut chain = vec![start];
        for i in 1..=divisions {
            let t = i as f64 / divisions as f64;
            let position = if i == divisions {
                end
            } else {
                a + (end - a) * t
            };
            chain.push(self.add_node(position));
        }
        for pair in chain.windows(2) {
            self.add_element(pair[0], pair[1], reference, material, section)?;
        }
        Ok(chain)
    }

    /// Adds one element between two existing nodes.
    pub fn add_element(
        &mut self,
        a: usize,
        b: usize,
        reference: Vector3<f64>,
        material: Material,
        section: Section,
    ) -> Result<usize, ModelError> {
        let element =
            SpaceFrameElement::new(self.nodes[a], self.nodes[b], reference, material, section)
                .ok_or_else(|| {
                    ModelError::Singular(format!(
                        "element from node {a} to node {b} has zero length or its reference \
                         direction is parallel to it"
                    ))
                })?;
        self.elements.push(FrameElement {
            nodes: [a, b],
            element,
        });
        Ok(self.elements.len() - 1)
    }

    /// Restrains the given DOFs of a node.
    pub fn restrain(&mut self, node: usize, dofs: &[Dof]) -> &mut Self {
        for &d in dofs {
            self.restrained[node * DOFS_PER_NODE + d as usize] = true;
        }
        self
    }

    /// Clamps a node (all six DOFs restrained).
    pub fn clamp(&mut self, node: usize) -> &mut Self {
        self.restrain(node, &Dof::ALL)
    }

    /// Restrains the out-of-plane DOFs (u_Y, theta_X, theta_Z) of every node: the X–Z frame.
    pub fn planar(&mut self, planar: bool) -> &mut Self {
        self.planar = planar;
        self
    }

    /// Numbers the free DOFs in node order and returns the frame.
    pub fn build(&self) -> Result<Frame, ModelError> {
        if self.elements.is_empty() {
            return Err(ModelError::parameter("elements", 0, "at least one element"));
        }
        let mut restrained = self.restrained.clone();
        if self.planar {
            for node in 0..self.nodes.len() {
                for d in Dof::OUT_OF_PLANE {
                    restrained[node * DOFS_PER_NODE + d as usize] = true;
                }
            }
        }
        let mut free_index = vec![None; restrained.len()];
        let mut free_dofs = Vec::new();
        let mut restrained_dofs = Vec::new();
        for (dof, &fixed) in restrained.iter().enumerate() {
            if fixed {
                restrained_dofs.push(dof);
            } else {
                free_index[dof] = Some(free_dofs.len());
                free_dofs.push(dof);
            }
        }
        if free_dofs.is_empty() {
            return Err(ModelError::Singular("every DOF is restrained".into()));
        }
        Ok(Frame {
            nodes: self.nodes.clone(),
            elements: self.elements.clone(),
            free_index,
            free_dofs,
            restrained_dofs,
        })
    }
}
