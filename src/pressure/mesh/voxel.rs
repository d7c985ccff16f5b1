//! Voxel meshing of an implicitly described solid: a regular grid of cubic
//! cells, each classified at its centre as outside, soft tissue or one of
//! several embedded bodies (bones); the tissue cells are split into the six
//! Kuhn tetrahedra of [`super::structured_box`], so the mesh is conforming.
//! Boundaries are staircases of cell faces — coarse, but robust and exactly
//! reproducible.
//!
//! Output sets: one region of soft tissue, face set `"skin"` (tissue faces
//! towards outside cells, where a skin membrane can go), for each body its
//! tissue-side face set and
//! node set (the body surface), and for faces on the grid box the side
//! names `"x-"` … `"z+"` (cut planes of a truncated model).

use super::structured::{kuhn_tets, SIDE_NAMES};
use super::{ElementKind, Face, Mesh, TET_FACES};
use nalgebra::Vector3;
use std::collections::BTreeMap;

/// Classification of a cell centre.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Voxel {
    Outside,
    Tissue,
    /// Inside body `k` (index into the body names).
    Body(usize),
}

/// The grid: `cells` cubes of edge `size` from `origin` (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VoxelGrid {
    pub origin: Vector3<f64>,
    pub size: f64,
    pub cells: [usize; 3],
}

impl VoxelGrid {
    fn centre(&self, c: [usize; 3]) -> Vector3<f64> {
        self.origin
            + Vector3::new(c[0] as f64 + 0.5, c[1] as f64 + 0.5, c[2] as f64 + 0.5) * self.size
    }
}

/// Region id of the soft tissue, the voxel mesh's only region.
pub const TISSUE_REGION: usize = 0;

/// Meshes the tissue cells of `grid` (see the module docs); `bodies` names
/// the [`Voxel::Body`] indices.
///
/// # Panics
/// If no cell is tissue.
pub fn voxel_mesh(
    grid: VoxelGrid,
    bodies: &[&str],
    classify: impl Fn(Vector3<f64>) -> Voxel,
) -> Mesh {
    let [nx, ny, nz] = grid.cells;
    let cell_id = |c: [usize; 3]| c[0] + nx * (c[1] + ny * c[2]);
    let mut kind = Vec::with_capacity(nx * ny * nz);
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                kind.push(classify(grid.centre([i, j, k])));
            }
        }
    }
    assert!(kind.contains(&Voxel::Tissue), "no tissue cell in the grid");
    let dims = [nx + 1, ny + 1, nz + 1];
    let point_id = |g: [usize; 3]| g[0] + dims[0] * (g[1] + dims[1] * g[2]);
    // Grid points used by tissue cells get consecutive node ids in
    // lexicographic order.
    let mut node_of = vec![usize::MAX; dims.iter().product()];
    let mut connectivity = Vec::new();
    let mut cell_of_element = Vec::new();
    for (c, &v) in kind.iter().enumerate() {
        if v != Voxel::Tissue {
            continue;
        }
        let base = [c % nx, (c / nx) % ny, c / (nx * ny)];
        for tet in kuhn_tets(base, 1) {
            connectivity.extend(tet.iter().map(|&g| point_id(g)));
            cell_of_element.push(base);
        }
    }
    let mut used: Vec<usize> = connectivity.clone();
    used.sort_unstable();
    used.dedup();
    let nodes = used
        .iter()
        .enumerate()
        .map(|(n, &p)| {
            node_of[p] = n;
            let g = [
                p % dims[0],
                (p / dims[0]) % dims[1],
                p / (dims[0] * dims[1]),
            ];
            grid.origin + Vector3::new(g[0] as f64, g[1] as f64, g[2] as f64) * grid.size
        })
        .collect();
    let grid_point: Vec<[usize; 3]> = connectivity
        .iter()
        .map(|&p| {
            [
                p % dims[0],
                (p / dims[0]) % dims[1],
                p / (dims[0] * dims[1]),
            ]
        })
        .collect();
    connectivity.iter_mut().for_each(|p| *p = node_of[*p]);
    let mut mesh = Mesh::new(ElementKind::Tet4, nodes, connectivity, "soft_tissue");
    let neighbour = |cell: [usize; 3], axis: usize, high: bool| -> Option<Voxel> {
        let mut c = cell;
        if high {
            c[axis] += 1;
            (c[axis] < grid.cells[axis]).then(|| kind[cell_id(c)])
        } else {
            (c[axis] > 0).then(|| {
                c[axis] -= 1;
                kind[cell_id(c)]
            })
        }
    };
    for element in 0..mesh.element_count() {
        let cell = cell_of_element[element];
        let corners = &grid_point[4 * element..4 * element + 4];
        for (local, f) in TET_FACES.iter().enumerate() {
            let Some((axis, high)) = cell_side(cell, f.map(|k| corners[k])) else {
                continue;
            };
            let name = match neighbour(cell, axis, high) {
                None => SIDE_NAMES[axis][usize::from(high)].to_owned(),
                Some(Voxel::Outside) => "skin".to_owned(),
                Some(Voxel::Body(b)) => bodies[b].to_owned(),
                Some(Voxel::Tissue) => continue,
            };
            mesh.face_sets
                .entry(name)
                .or_default()
                .push(Face { element, local });
        }
    }
    mesh.node_sets = face_set_nodes(&mesh);
    mesh
}

/// The cell side (axis, high?) a tetrahedron face lies on, if any: all three
/// corners share the grid coordinate of one of the cell's faces.
fn cell_side(cell: [usize; 3], corners: [[usize; 3]; 3]) -> Option<(usize, bool)> {
    (0..3).find_map(|axis| {
        [false, true].into_iter().find_map(|high| {
            let plane = cell[axis] + usize::from(high);
            corners
                .iter()
                .all(|c| c[axis] == plane)
                .then_some((axis, high))
        })
    })
}

/// A node set of the corner nodes of every face set.
fn face_set_nodes(mesh: &Mesh) -> BTreeMap<String, Vec<usize>> {
    mesh.face_sets
        .iter()
        .map(|(name, faces)| {
            let mut nodes: Vec<usize> = faces.iter().flat_map(|&f| mesh.face_nodes(f)).collect();
            nodes.sort_unstable();
            nodes.dedup();
            (name.clone(), nodes)
        })
        .collect()
}
