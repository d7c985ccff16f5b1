//! Tetrahedral meshes: nodes, TET4 or TET10 connectivity (CalculiX C3D4 /
//! C3D10 node order), one region id per element (→ a material section),
//! named node sets and named boundary-face sets.
//!
//! * [`structured_box`] — deterministic box mesher (cushion block, tests);
//! * [`read_msh`] — Gmsh MSH 4.1 ASCII importer (buttocks geometry);
//! * [`voxel_mesh`] — conforming TET4 mesh of an implicitly classified
//!   solid on a regular grid (procedural buttocks geometry);
//! * [`snap`] — moves voxel boundary nodes onto implicit surfaces;
//! * [`quality`] — dihedral-angle and radius-ratio report;
//! * [`vtu`] — VTK XML output for ParaView.

mod gmsh;
pub mod quality;
pub mod snap;
mod structured;
pub mod vtu;

pub use gmsh::{read_msh, MshError};
mod voxel;

pub use structured::{paraboloid_block, structured_box};
pub use voxel::{voxel_mesh, Voxel, VoxelGrid, TISSUE_REGION};

use super::element::TET10_EDGES;
use nalgebra::Vector3;
use std::collections::BTreeMap;

/// Element type of a mesh (one type per mesh).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElementKind {
    /// Linear 4-node tetrahedron.
    Tet4,
    /// Quadratic 10-node tetrahedron.
    Tet10,
}

impl ElementKind {
    /// Nodes per element.
    pub fn nodes_per_element(self) -> usize {
        match self {
            ElementKind::Tet4 => 4,
            ElementKind::Tet10 => 10,
        }
    }
}

/// Corners of the four faces of a tetrahedron, ordered so that
/// `(x1 − x0) × (x2 − x0)` is the outward normal of a positive element.
pub const TET_FACES: [[usize; 3]; 4] = [[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]];

/// A boundary face: local face [`TET_FACES`]`[local]` of element `element`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Face {
    pub element: usize,
    pub local: usize,
}

/// A tetrahedral mesh (SI units: coordinates in m).
#[derive(Clone, Debug)]
pub struct Mesh {
    pub kind: ElementKind,
    pub nodes: Vec<Vector3<f64>>,
    /// Element connectivity, `kind.nodes_per_element()` entries per element.
    connectivity: Vec<usize>,
    /// Region (material section) of every element, indexing `region_names`.
    pub regions: Vec<usize>,
    pub region_names: Vec<String>,
    pub node_sets: BTreeMap<String, Vec<usize>>,
    pub face_sets: BTreeMap<String, Vec<Face>>,
}

impl Mesh {
    /// Mesh of one region named `region` without sets.
    ///
    /// # Panics
    /// If the connectivity length is not a multiple of the element size or
    /// refers to a missing node.
    pub fn new(
        kind: ElementKind,
        nodes: Vec<Vector3<f64>>,
        connectivity: Vec<usize>,
        region: &str,
    ) -> Self {
        assert_eq!(connectivity.len() % kind.nodes_per_element(), 0);
        assert!(connectivity.iter().all(|&n| n < nodes.len()));
        let elements = connectivity.len() / kind.nodes_per_element();
        Self {
            kind,
            nodes,
            connectivity,
            regions: vec![0; elements],
            region_names: vec![region.to_owned()],
            node_sets: BTreeMap::new(),
            face_sets: BTreeMap::new(),
        }
    }

    pub fn element_count(&self) -> usize {
        self.regions.len()
    }

    /// Node ids of element `e`.
    pub fn element(&self, e: usize) -> &[usize] {
        let n = self.kind.nodes_per_element();
        &self.connectivity[n * e..n * (e + 1)]
    }

    /// Node ids of a face: 3 corners, then for TET10 the mid-edge nodes of
    /// edges (0,1), (1,2), (2,0) of the face.
    pub fn face_nodes(&self, face: Face) -> Vec<usize> {
        let conn = self.element(face.element);
        let c = TET_FACES[face.local];
        let mut out: Vec<usize> = c.iter().map(|&k| conn[k]).collect();
        if self.kind == ElementKind::Tet10 {
            for (p, q) in [(c[0], c[1]), (c[1], c[2]), (c[2], c[0])] {
                out.push(conn[4 + tet10_edge_index(p, q)]);
            }
        }
        out
    }

    /// Outward-oriented linear triangles covering the faces: a TET10 face is
    /// split at its mid-edge nodes into four, so that every face node carries
    /// a share of the surface (a quadratic face's consistent corner weight
    /// `∫N dA` is zero, which would leave corner nodes out of contact).
    pub fn surface_triangles(&self, faces: &[Face]) -> Vec<[usize; 3]> {
        faces
            .iter()
            .flat_map(|&f| {
                let n = self.face_nodes(f);
                match self.kind {
                    ElementKind::Tet4 => vec![[n[0], n[1], n[2]]],
                    ElementKind::Tet10 => vec![
                        [n[0], n[3], n[5]],
                        [n[3], n[1], n[4]],
                        [n[5], n[4], n[2]],
                        [n[3], n[4], n[5]],
                    ],
                }
            })
            .collect()
    }

    /// Consistent nodal areas `∫ N_a dA` (m²) of the faces, for traction
    /// loads: `A/3` at TET4 face corners; for straight TET10 faces 0 at the
    /// corners and `A/3` at the mid-edge nodes.
    pub fn face_nodal_areas(&self, faces: &[Face]) -> Vec<(usize, f64)> {
        let mut out = Vec::new();
        for &f in faces {
            let n = self.face_nodes(f);
            let x = |k: usize| self.nodes[n[k]];
            let third = (x(1) - x(0)).cross(&(x(2) - x(0))).norm() / 6.0;
            let carriers = match self.kind {
                ElementKind::Tet4 => &n[..3],
                ElementKind::Tet10 => &n[3..],
            };
            out.extend(carriers.iter().map(|&node| (node, third)));
        }
        out
    }

    /// Appends the nodes and elements of `other` (same element kind) as a
    /// separate body: its regions follow this mesh's, and its sets are
    /// renamed `prefix` + name.
    ///
    /// # Panics
    /// If the element kinds differ.
    pub fn append(&mut self, other: &Mesh, prefix: &str) {
        assert_eq!(self.kind, other.kind, "one element kind per mesh");
        let offset = self.nodes.len();
        let elements = self.element_count();
        let regions = self.region_names.len();
        self.nodes.extend_from_slice(&other.nodes);
        self.connectivity
            .extend(other.connectivity.iter().map(|n| n + offset));
        self.regions
            .extend(other.regions.iter().map(|r| r + regions));
        self.region_names
            .extend(other.region_names.iter().map(|r| format!("{prefix}{r}")));
        for (name, set) in &other.node_sets {
            self.node_sets.insert(
                format!("{prefix}{name}"),
                set.iter().map(|n| n + offset).collect(),
            );
        }
        for (name, set) in &other.face_sets {
            let shifted = set.iter().map(|f| Face {
                element: f.element + elements,
                local: f.local,
            });
            self.face_sets
                .insert(format!("{prefix}{name}"), shifted.collect());
        }
    }

    /// The quadratic (TET10) version of a TET4 mesh: a node at the middle of
    /// every edge (shared between the elements of the edge), same regions
    /// and face sets; a node set gains the mid-edge nodes of the edges whose
    /// ends are both in it (a bone set stays the bone surface).
    ///
    /// # Panics
    /// If the mesh is not TET4.
    pub fn to_tet10(&self) -> Mesh {
        assert_eq!(self.kind, ElementKind::Tet4, "TET10 from a TET4 mesh");
        let mut nodes = self.nodes.clone();
        let mut mid_of: BTreeMap<(usize, usize), usize> = BTreeMap::new();
        let mut connectivity = Vec::with_capacity(10 * self.element_count());
        for e in 0..self.element_count() {
            let c = self.element(e);
            connectivity.extend_from_slice(c);
            for &(p, q) in &TET10_EDGES {
                let key = (c[p].min(c[q]), c[p].max(c[q]));
                let id = *mid_of.entry(key).or_insert_with(|| {
                    nodes.push((self.nodes[c[p]] + self.nodes[c[q]]) * 0.5);
                    nodes.len() - 1
                });
                connectivity.push(id);
            }
        }
        let node_sets = self
            .node_sets
            .iter()
            .map(|(name, set)| {
                let inside = |n: &usize| set.binary_search(n).is_ok();
                let mut grown = set.clone();
                grown.extend(
                    mid_of
                        .iter()
                        .filter(|((a, b), _)| inside(a) && inside(b))
                        .map(|(_, &m)| m),
                );
                grown.sort_unstable();
                (name.clone(), grown)
            })
            .collect();
        Mesh {
            kind: ElementKind::Tet10,
            nodes,
            connectivity,
            regions: self.regions.clone(),
            region_names: self.region_names.clone(),
            node_sets,
            face_sets: self.face_sets.clone(),
        }
    }

    /// Reference volume of element `e` from its corners (straight edges) (m³).
    pub fn corner_volume(&self, e: usize) -> f64 {
        let c = self.element(e);
        let x = |k: usize| self.nodes[c[k]];
        (x(1) - x(0)).cross(&(x(2) - x(0))).dot(&(x(3) - x(0))) / 6.0
    }
}

/// Index `e` of the TET10 mid-edge node `4 + e` between corners `p` and `q`.
fn tet10_edge_index(p: usize, q: usize) -> usize {
    TET10_EDGES
        .iter()
        .position(|&(a, b)| (a, b) == (p, q) || (a, b) == (q, p))
        .expect("every corner pair of a tetrahedron is an edge")
}

#[cfg(test)]
pub(crate) mod tests;
