//! Test-only meshing, assembly and a dense Newton solver for small meshes.

use super::{ElementError, TET10_EDGES};
use crate::pressure::material::Material;
use crate::pressure::mesh::kuhn_tets;
use nalgebra::{DMatrix, DVector, SMatrix, SVector, Vector3};
use std::collections::HashMap;

/// Element kernel signature shared by TET4 and TET10.
pub type Kernel<const N: usize, const D: usize> =
    fn(
        &[Vector3<f64>; N],
        &[Vector3<f64>; N],
        &dyn Material,
    ) -> Result<(SVector<f64, D>, SMatrix<f64, D, D>), ElementError>;

/// Nodes and element connectivity.
pub struct Mesh<const N: usize> {
    pub nodes: Vec<Vector3<f64>>,
    pub elements: Vec<[usize; N]>,
}

impl<const N: usize> Mesh<N> {
    pub fn element_nodes(&self, e: usize, values: &[Vector3<f64>]) -> [Vector3<f64>; N] {
        self.elements[e].map(|n| values[n])
    }
}

/// Cube `[0, size]³` of `n³` cells, each split into six Kuhn TET10s
/// (straight edges, mid-edge nodes at edge midpoints).
pub fn cube_tet10(n: usize, size: f64) -> Mesh<10> {
    let mut ids: HashMap<[usize; 3], usize> = HashMap::new();
    let mut nodes = Vec::new();
    let h = size / (2 * n) as f64;
    let mut node = |g: [usize; 3]| {
        *ids.entry(g).or_insert_with(|| {
            nodes.push(Vector3::new(g[0] as f64, g[1] as f64, g[2] as f64) * h);
            nodes.len() - 1
        })
    };
    let mut elements = Vec::new();
    for (i, j, k) in (0..n).flat_map(|i| (0..n).flat_map(move |j| (0..n).map(move |k| (i, j, k)))) {
        for c in kuhn_tets([2 * i, 2 * j, 2 * k], 2) {
            let mut conn = [0; 10];
            for a in 0..4 {
                conn[a] = node(c[a]);
            }
            for (e, &(p, q)) in TET10_EDGES.iter().enumerate() {
                conn[4 + e] = node([0, 1, 2].map(|d| (c[p][d] + c[q][d]) / 2));
            }
            elements.push(conn);
        }
    }
    Mesh { nodes, elements }
}

/// TET4 mesh on the corner nodes of a TET10 mesh (nodes renumbered).
pub fn corners_only(mesh: &Mesh<10>) -> Mesh<4> {
    let mut ids: HashMap<usize, usize> = HashMap::new();
    let mut nodes = Vec::new();
    let elements = mesh
        .elements
        .iter()
        .map(|c| {
            [c[0], c[1], c[2], c[3]].map(|n| {
                *ids.entry(n).or_insert_with(|| {
                    nodes.push(mesh.nodes[n]);
                    nodes.len() - 1
                })
            })
        })
        .collect();
    Mesh { nodes, elements }
}

/// Moves the nodes selected by `corner_shift` and recentres every mid-edge
/// node on its (straight) edge.
pub fn distort(mesh: &mut Mesh<10>, mut corner_shift: impl FnMut(usize) -> Vector3<f64>) {
    let corners: Vec<usize> = mesh.elements.iter().flat_map(|c| c[..4].to_vec()).collect();
    for n in corners
        .into_iter()
        .collect::<std::collections::BTreeSet<_>>()
    {
        mesh.nodes[n] += corner_shift(n);
    }
    for c in mesh.elements.clone() {
        for (e, &(p, q)) in TET10_EDGES.iter().enumerate() {
            mesh.nodes[c[4 + e]] = (mesh.nodes[c[p]] + mesh.nodes[c[q]]) * 0.5;
        }
    }
}

fn to_vectors(u: &DVector<f64>) -> Vec<Vector3<f64>> {
    (0..u.len() / 3)
        .map(|n| Vector3::new(u[3 * n], u[3 * n + 1], u[3 * n + 2]))
        .collect()
}

/// Global internal force and dense tangent stiffness.
pub fn assemble<const N: usize, const D: usize>(
    mesh: &Mesh<N>,
    kernel: Kernel<N, D>,
    u: &DVector<f64>,
    mat: &dyn Material,
) -> Result<(DVector<f64>, DMatrix<f64>), ElementError> {
    let ndof = 3 * mesh.nodes.len();
    let (mut f, mut k) = (DVector::zeros(ndof), DMatrix::zeros(ndof, ndof));
    let uv = to_vectors(u);
    for (e, conn) in mesh.elements.iter().enumerate() {
        let (fe, ke) = kernel(
            &mesh.element_nodes(e, &mesh.nodes),
            &mesh.element_nodes(e, &uv),
            mat,
        )?;
        let dofs: Vec<usize> = conn
            .iter()
            .flat_map(|&n| [3 * n, 3 * n + 1, 3 * n + 2])
            .collect();
        for (p, &gp) in dofs.iter().enumerate() {
            f[gp] += fe[p];
            for (q, &gq) in dofs.iter().enumerate() {
                k[(gp, gq)] += ke[(p, q)];
            }
        }
    }
    Ok((f, k))
}

/// Quasi-static solution with prescribed DOFs `(dof, value)` ramped over
/// `steps` increments and zero external force elsewhere (Newton–Raphson; the
/// prescribed increment enters the first iteration through `K_fp Δu_p`).
/// Returns the displacement and the internal (reaction) force.
pub fn solve_displacement_controlled<const N: usize, const D: usize>(
    mesh: &Mesh<N>,
    kernel: Kernel<N, D>,
    mat: &dyn Material,
    prescribed: &[(usize, f64)],
    steps: usize,
) -> (DVector<f64>, DVector<f64>) {
    let ndof = 3 * mesh.nodes.len();
    let mut fixed = vec![false; ndof];
    prescribed.iter().for_each(|&(d, _)| fixed[d] = true);
    let free: Vec<usize> = (0..ndof).filter(|&d| !fixed[d]).collect();
    let mut u = DVector::zeros(ndof);
    for _ in 0..steps {
        let mut du_fixed = DVector::zeros(ndof);
        prescribed
            .iter()
            .for_each(|&(d, v)| du_fixed[d] = v / steps as f64);
        for iteration in 0.. {
            let (f, k) = assemble(mesh, kernel, &u, mat).expect("element failure in Newton solve");
            let rhs = -(&f + &k * &du_fixed);
            let r = DVector::from_iterator(free.len(), free.iter().map(|&d| rhs[d]));
            if iteration > 0 && r.norm() <= 1e-11 * f.norm() {
                break;
            }
            assert!(
                iteration < 25,
                "Newton did not converge: |r| = {:e}",
                r.norm()
            );
            let kff = DMatrix::from_fn(free.len(), free.len(), |p, q| k[(free[p], free[q])]);
            let du = kff.lu().solve(&r).expect("singular stiffness");
            u += &du_fixed;
            free.iter().enumerate().for_each(|(p, &d)| u[d] += du[p]);
            du_fixed.fill(0.0);
        }
    }
    let (f, _) = assemble(mesh, kernel, &u, mat).expect("element failure");
    (u, f)
}
