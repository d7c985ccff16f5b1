//! Global assembly of a solid model: internal force and sparse tangent over
//! all elements with per-region material sections, consistent gravity and
//! nodal loads, and the Dirichlet and held DOFs the Newton corrections leave out.
//!
//! The residual at load factor `λ` is `r(u) = f_int(u) − λ f_ext`; a contact
//! interface adds its own force and tangent on top (see `super::contact`).

mod sparse;
#[cfg(test)]
pub(crate) mod tests;

pub use sparse::SparseMatrix;

use super::element::{
    membrane_force_and_stiffness, tet10_internal_force, tet10_nodal_volumes, tet4_internal_force,
    tet4_nodal_volumes, ElementError, Kernel, MembraneSection,
};
use super::material::Material;
use super::mesh::{ElementKind, Mesh};
use super::rigid::RigidBodies;
use nalgebra::{SMatrix, SVector, Vector3};
use std::fmt;

/// Material and mass density of one mesh region.
pub struct Section {
    pub material: Box<dyn Material>,
    /// Reference mass density `ρ0` (kg/m³), used for gravity.
    pub density: f64,
}

/// Membrane triangles (mesh node ids) sharing the solid's nodes, e.g. a
/// skin on its surface, with their section and mass density (kg/m³).
pub struct MembraneLayer {
    pub triangles: Vec<[usize; 3]>,
    pub section: MembraneSection,
    pub density: f64,
}

/// An element that could not be evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AssemblyError {
    /// Tetrahedron index; past the tetrahedra, the membrane triangles
    /// count on in layer order.
    pub element: usize,
    pub error: ElementError,
}

impl fmt::Display for AssemblyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "element {}: {}", self.element, self.error)
    }
}

impl std::error::Error for AssemblyError {}

/// A model's tangent matrix with the storage index of every element's and
/// membrane triangle's node-pair blocks, so that assembly does no pattern
/// searches; it dereferences to the matrix.
#[derive(Clone, Debug)]
pub struct Tangent {
    matrix: SparseMatrix,
    /// [`SparseMatrix::block_starts`] of each element, then of each
    /// membrane triangle.
    blocks: Vec<u32>,
}

impl Tangent {
    /// The matrix, and the block starts from index `offset` on.
    fn split(&mut self, offset: usize) -> (&mut SparseMatrix, &[u32]) {
        (&mut self.matrix, &self.blocks[offset..])
    }
}

impl std::ops::Deref for Tangent {
    type Target = SparseMatrix;
    fn deref(&self) -> &SparseMatrix {
        &self.matrix
    }
}

impl std::ops::DerefMut for Tangent {
    fn deref_mut(&mut self) -> &mut SparseMatrix {
        &mut self.matrix
    }
}

/// A mesh with sections, loads and prescribed displacements, all loads and
/// prescribed values proportional to the load factor `λ ∈ [0, 1]`.
pub struct Model {
    pub mesh: Mesh,
    /// One section per mesh region.
    pub sections: Vec<Section>,
    /// Gravitational acceleration (m/s²) at `λ = 1`.
    pub gravity: Vector3<f64>,
    /// `(dof, force N)` at `λ = 1`; DOF `3 n + i` is component `i` of node `n`.
    pub nodal_forces: Vec<(usize, f64)>,
    /// `(dof, displacement m)` at `λ = 1`.
    pub dirichlet: Vec<(usize, f64)>,
    /// Rigid bodies whose DOFs follow the nodal ones (see [`RigidBodies::dof`]).
    pub rigid: RigidBodies,
    pub membranes: Vec<MembraneLayer>,
}

impl Model {
    /// Model without loads or constraints.
    ///
    /// # Panics
    /// If there are fewer sections than mesh regions.
    pub fn new(mesh: Mesh, sections: Vec<Section>) -> Self {
        assert!(
            sections.len() >= mesh.region_names.len(),
            "one section per region needed"
        );
        Self {
            mesh,
            sections,
            gravity: Vector3::zeros(),
            nodal_forces: Vec::new(),
            dirichlet: Vec::new(),
            rigid: RigidBodies::default(),
            membranes: Vec::new(),
        }
    }

    /// Nodal DOFs followed by six per rigid body.
    pub fn dof_count(&self) -> usize {
        3 * self.mesh.nodes.len() + self.rigid.dof_count()
    }

    /// Global index of DOF `k` (0–2 translation, 3–5 rotation vector) of
    /// rigid body `body`.
    pub fn rigid_dof(&self, body: usize, k: usize) -> usize {
        RigidBodies::dof(self.mesh.nodes.len(), body, k)
    }

    /// Prescribes displacement component `component` of every node of the
    /// node set `set` to `value` (m) at `λ = 1`.
    ///
    /// # Panics
    /// If the set does not exist.
    pub fn prescribe(&mut self, set: &str, component: usize, value: f64) {
        let nodes = &self.mesh.node_sets[set];
        self.dirichlet
            .extend(nodes.iter().map(|&n| (3 * n + component, value)));
    }

    /// Adds a dead-load traction `traction` (Pa, per reference area) on the
    /// face set `set` at `λ = 1` as consistent nodal forces.
    ///
    /// # Panics
    /// If the set does not exist.
    pub fn apply_traction(&mut self, set: &str, traction: Vector3<f64>) {
        for (node, area) in self.mesh.face_nodal_areas(&self.mesh.face_sets[set]) {
            for i in 0..3 {
                if traction[i] != 0.0 {
                    self.nodal_forces.push((3 * node + i, traction[i] * area));
                }
            }
        }
    }

    /// Nodes that belong to no element (they carry no stiffness; a Gmsh file
    /// may hold geometry points that are not mesh nodes of any tetrahedron).
    pub fn orphan_nodes(&self) -> Vec<usize> {
        let mut used = vec![false; self.mesh.nodes.len()];
        for e in 0..self.mesh.element_count() {
            self.mesh.element(e).iter().for_each(|&n| used[n] = true);
        }
        (0..used.len()).filter(|&n| !used[n]).collect()
    }

    /// Sparsity pattern of the elements, the rigid bodies (two pseudo-nodes
    /// each) and extra coupled node groups.
    pub fn pattern(&self, extra: &[Vec<usize>]) -> SparseMatrix {
        let elements = (0..self.mesh.element_count()).map(|e| self.mesh.element(e));
        let membranes = self.membrane_triangles().map(|(_, t)| t.as_slice());
        let rigid = self.rigid.couplings(&self.mesh, extra);
        let extra = extra.iter().chain(&rigid).map(Vec::as_slice).chain(membranes);
        let pseudo_nodes = self.rigid.dof_count() / 3;
        SparseMatrix::with_node_groups(self.mesh.nodes.len() + pseudo_nodes, elements.chain(extra))
    }

    /// Tangent over the [`Self::pattern`] of `extra`.
    pub fn tangent(&self, extra: &[Vec<usize>]) -> Tangent {
        let elements = (0..self.mesh.element_count()).map(|e| self.mesh.element(e));
        let membranes = || self.membrane_triangles().map(|(_, t)| t.as_slice());
        let matrix = self.pattern(extra);
        let blocks = elements
            .chain(membranes())
            .flat_map(|nodes| matrix.block_starts(nodes))
            .map(|p| u32::try_from(p).expect("tangent storage beyond u32 indices"))
            .collect();
        Tangent { matrix, blocks }
    }

    /// External force `f_ext` at `λ = 1` (N): consistent gravity
    /// `ρ0 g ∫ N_a dV0` plus nodal forces.
    pub fn external_force(&self) -> Result<Vec<f64>, AssemblyError> {
        let mut f = vec![0.0; self.dof_count()];
        for e in 0..self.mesh.element_count() {
            let conn = self.mesh.element(e);
            let x0: Vec<Vector3<f64>> = conn.iter().map(|&n| self.mesh.nodes[n]).collect();
            let volumes = match self.mesh.kind {
                ElementKind::Tet4 => {
                    tet4_nodal_volumes(&x0[..].try_into().expect("4 nodes")).map(|v| v.to_vec())
                }
                ElementKind::Tet10 => {
                    tet10_nodal_volumes(&x0[..].try_into().expect("10 nodes")).map(|v| v.to_vec())
                }
            }
            .map_err(|error| AssemblyError { element: e, error })?;
            let body = self.gravity * self.sections[self.mesh.regions[e]].density;
            for (&n, v) in conn.iter().zip(volumes) {
                for i in 0..3 {
                    f[3 * n + i] += body[i] * v;
                }
            }
        }
        for (layer, t) in self.membrane_triangles() {
            let x = t.map(|n| self.mesh.nodes[n]);
            let weight = self.gravity * (layer.density * layer.section.thickness / 6.0)
                * (x[1] - x[0]).cross(&(x[2] - x[0])).norm();
            for n in t {
                for i in 0..3 {
                    f[3 * n + i] += weight[i];
                }
            }
        }
        for &(dof, value) in &self.nodal_forces {
            f[dof] += value;
        }
        Ok(f)
    }

    /// Every membrane triangle with its layer.
    fn membrane_triangles(&self) -> impl Iterator<Item = (&MembraneLayer, &[usize; 3])> {
        self.membranes
            .iter()
            .flat_map(|layer| layer.triangles.iter().map(move |t| (layer, t)))
    }

    /// Internal force `f_int(u)` into `force` and, if given, the tangent
    /// `∂f_int/∂u` into `tangent` (overwritten; from [`Self::tangent`]).
    pub fn internal_force(
        &self,
        u: &[f64],
        force: &mut [f64],
        tangent: Option<&mut Tangent>,
    ) -> Result<(), AssemblyError> {
        self.internal_force_on_threads(1, u, force, tangent)
    }

    /// [`Self::internal_force`] with the elements evaluated on `threads`
    /// threads (1: on the caller's); the same to the bit for any number.
    pub fn internal_force_on_threads(
        &self,
        threads: usize,
        u: &[f64],
        force: &mut [f64],
        tangent: Option<&mut Tangent>,
    ) -> Result<(), AssemblyError> {
        force.fill(0.0);
        let mut tangent = tangent;
        if let Some(k) = tangent.as_deref_mut() {
            k.fill_zero();
        }
        match self.mesh.kind {
            ElementKind::Tet4 => self.assemble_elements::<4, 12>(
                tet4_internal_force,
                u,
                threads,
                force,
                tangent.as_deref_mut(),
            ),
            ElementKind::Tet10 => self.assemble_elements::<10, 30>(
                tet10_internal_force,
                u,
                threads,
                force,
                tangent.as_deref_mut(),
            ),
        }?;
        self.assemble_membranes(u, force, tangent)
    }

    fn assemble_membranes(
        &self,
        u: &[f64],
        force: &mut [f64],
        mut tangent: Option<&mut Tangent>,
    ) -> Result<(), AssemblyError> {
        let first = self.mesh.element_count();
        let offset = first * self.mesh.kind.nodes_per_element().pow(2);
        for (k, (layer, t)) in self.membrane_triangles().enumerate() {
            let x0 = t.map(|n| self.mesh.nodes[n]);
            let ue = t.map(|n| Vector3::new(u[3 * n], u[3 * n + 1], u[3 * n + 2]));
            let (fe, ke) = membrane_force_and_stiffness(&layer.section, &x0, &ue)
                .map_err(|error| AssemblyError { element: first + k, error })?;
            let blocks = tangent.as_deref_mut().map(|t| t.split(offset + 9 * k));
            scatter(t, &fe, &ke, force, blocks);
        }
        Ok(())
    }

    fn assemble_elements<const N: usize, const D: usize>(
        &self,
        kernel: Kernel<N, D>,
        u: &[f64],
        threads: usize,
        force: &mut [f64],
        mut tangent: Option<&mut Tangent>,
    ) -> Result<(), AssemblyError> {
        let count = self.mesh.element_count();
        let mut batch = ElementBatch::<D>::default();
        for first in (0..count).step_by(BATCH_ELEMENTS) {
            let elements = first..(first + BATCH_ELEMENTS).min(count);
            batch.evaluate(self, kernel, u, elements.clone(), tangent.is_some(), threads);
            for (k, e) in elements.enumerate() {
                let fe = batch.forces[k]
                    .as_ref()
                    .map_err(|&error| AssemblyError { element: e, error })?;
                let ke = batch.stiffness.get(k).unwrap_or(&batch.no_stiffness);
                let blocks = tangent.as_deref_mut().map(|t| t.split(N * N * e));
                scatter(self.mesh.element(e), fe, ke, force, blocks);
            }
        }
        Ok(())
    }

    /// Force and, if `with_tangent`, stiffness of element `e` at `u`.
    fn element_response<const N: usize, const D: usize>(
        &self,
        kernel: Kernel<N, D>,
        u: &[f64],
        e: usize,
        stiffness: Option<&mut SMatrix<f64, D, D>>,
    ) -> Result<SVector<f64, D>, ElementError> {
        let conn: &[usize; N] = self.mesh.element(e).try_into().expect("element size");
        let x0 = conn.map(|n| self.mesh.nodes[n]);
        let ue = conn.map(|n| Vector3::new(u[3 * n], u[3 * n + 1], u[3 * n + 2]));
        kernel(&x0, &ue, self.sections[self.mesh.regions[e]].material.as_ref(), stiffness)
    }
}

/// Elements evaluated before their results are added to the force and the
/// matrix: enough to share among threads, few enough that the results stay
/// in cache (2.4 MB of TET4 results).
const BATCH_ELEMENTS: usize = 2048;

type ElementResult<const D: usize> = Result<SVector<f64, D>, ElementError>;

/// One thread's share of a batch: its first element, and where its forces
/// and (with a tangent) stiffness matrices go.
type Share<'a, const D: usize> = (usize, &'a mut [ElementResult<D>], &'a mut [SMatrix<f64, D, D>]);

/// The responses of a batch of elements, in element order.
struct ElementBatch<const D: usize> {
    forces: Vec<ElementResult<D>>,
    /// Empty for a residual-only evaluation.
    stiffness: Vec<SMatrix<f64, D, D>>,
    no_stiffness: SMatrix<f64, D, D>,
}

impl<const D: usize> Default for ElementBatch<D> {
    fn default() -> Self {
        Self {
            forces: Vec::new(),
            stiffness: Vec::new(),
            no_stiffness: SMatrix::zeros(),
        }
    }
}

impl<const D: usize> ElementBatch<D> {
    /// Evaluates `elements` on `threads` threads, each taking a contiguous
    /// share. The results are added in element order afterwards, so the
    /// assembled force and matrix are the same to the bit for any number of
    /// threads.
    fn evaluate<const N: usize>(
        &mut self,
        model: &Model,
        kernel: Kernel<N, D>,
        u: &[f64],
        elements: std::ops::Range<usize>,
        with_tangent: bool,
        threads: usize,
    ) {
        let count = elements.len();
        self.forces.clear();
        self.forces.resize(count, Ok(SVector::zeros()));
        self.stiffness.clear();
        self.stiffness.resize(if with_tangent { count } else { 0 }, SMatrix::zeros());
        let share = count.div_ceil(threads.max(1)).max(1);
        let mut stiffness: Vec<&mut [SMatrix<f64, D, D>]> =
            self.stiffness.chunks_mut(share).collect();
        let shares: Vec<Share<'_, D>> = self
            .forces
            .chunks_mut(share)
            .enumerate()
            .map(|(t, forces)| {
                let ke = stiffness.get_mut(t).map(std::mem::take).unwrap_or_default();
                (elements.start + t * share, forces, ke)
            })
            .collect();
        let evaluate_share = |(first, forces, ke): Share<'_, D>| {
            for (k, fe) in forces.iter_mut().enumerate() {
                *fe = model.element_response(kernel, u, first + k, ke.get_mut(k));
            }
        };
        std::thread::scope(|scope| {
            let mut shares = shares.into_iter();
            let own = shares.next();
            for share in shares {
                scope.spawn(move || evaluate_share(share));
            }
            own.map(evaluate_share);
        });
    }
}

/// Adds an element's force `fe` and tangent `ke` (node-major over `nodes`)
/// to `force` and to the matrix at the element's block starts.
fn scatter<const D: usize>(
    nodes: &[usize],
    fe: &SVector<f64, D>,
    ke: &SMatrix<f64, D, D>,
    force: &mut [f64],
    tangent: Option<(&mut SparseMatrix, &[u32])>,
) {
    for (a, &n) in nodes.iter().enumerate() {
        for i in 0..3 {
            force[3 * n + i] += fe[3 * a + i];
        }
    }
    if let Some((k, starts)) = tangent {
        let starts = starts.iter().map(|&p| p as usize);
        k.add_node_block_at(nodes, starts, |p, q| ke[(p, q)]);
    }
}

/// Prescribed and held DOFs of a model. The Newton corrections leave them
/// out (the linear solves are over the free DOFs); a prescribed value not
/// yet reached enters the right-hand side as `−K_fp Δu_p` instead.
pub struct Constraints {
    fixed: Vec<bool>,
    /// `(dof, value at λ = 1)`, last definition of a DOF wins.
    values: Vec<(usize, f64)>,
}

impl Constraints {
    pub fn new(ndof: usize, dirichlet: &[(usize, f64)]) -> Self {
        let mut fixed = vec![false; ndof];
        dirichlet.iter().for_each(|&(d, _)| fixed[d] = true);
        Self {
            fixed,
            values: dirichlet.to_vec(),
        }
    }

    /// Holds `dofs` as well, without a prescribed value: DOFs another part
    /// of the model sets (rigid-body slaves).
    pub fn hold(mut self, dofs: &[usize]) -> Self {
        dofs.iter().for_each(|&d| self.fixed[d] = true);
        self
    }

    pub fn is_fixed(&self, dof: usize) -> bool {
        self.fixed[dof]
    }

    /// Whether each DOF is fixed.
    pub fn fixed(&self) -> &[bool] {
        &self.fixed
    }

    /// Prescribed values at `lambda` minus `u` on the fixed DOFs, 0 elsewhere,
    /// into `d`; `true` if some fixed DOF is not at its value.
    pub fn remaining(&self, lambda: f64, u: &[f64], d: &mut [f64]) -> bool {
        d.fill(0.0);
        for &(dof, v) in &self.values {
            d[dof] = lambda * v - u[dof];
        }
        d.iter().any(|&x| x != 0.0)
    }

}
