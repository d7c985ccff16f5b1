//! Rigid bodies (bones) in the solid model, kept apart from the elements in
//! the manner of FEBio's rigid-body module.
//!
//! A body has six DOFs `q = (t, θ)` — translation of its centre `c` and a
//! total rotation vector (finite rotation, [`rotation`]) — stored after the
//! nodal DOFs: body `b` owns global DOFs `3 n_nodes + 6 b + k`, so the
//! sparse pattern sees it as two extra pseudo-nodes `n_nodes + 2b` (`t`)
//! and `n_nodes + 2b + 1` (`θ`).
//!
//! Its mesh nodes (a bone surface) follow it exactly by master–slave
//! elimination, `u_a = t + R(θ) r_a − r_a` with `r_a = X_a − c`: after the
//! element and contact assembly, every slave's residual and tangent rows and
//! columns are transformed onto the body DOFs with `G_a = ∂u_a/∂q`, plus the
//! geometric term `Σ_i r_ai ∂²u_ai/∂q²` (the rotation is nonlinear), and the
//! slave DOFs are then held like prescribed ones. After each update the
//! slaves are placed on the body again, so they never drift.
//!
//! Loads: dead forces at body-fixed points (weight at the centre of mass, an
//! upper-body load) — their moment arm rotates with the body, which adds a
//! load stiffness. Joints: spherical (a shared point) by a stiff penalty.
//! Prescribed body DOFs are ordinary Dirichlet DOFs ([`RigidBodies::dof`]).

pub mod rotation;
#[cfg(test)]
mod tests;

use super::assembly::SparseMatrix;
use super::mesh::Mesh;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use rotation::{rotate, rotate_hessians, rotate_jacobian};
use std::collections::BTreeMap;

type Matrix6 = SMatrix<f64, 6, 6>;
type Vector6 = SVector<f64, 6>;
/// `∂u/∂q` of a body-fixed point: `[I | ∂(R r)/∂θ]`.
type PointJacobian = SMatrix<f64, 3, 6>;

/// A dead force (N, at `λ = 1`) at a body-fixed point (reference position, m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointLoad {
    pub point: Vector3<f64>,
    pub force: Vector3<f64>,
}

/// A rigid body: its centre, slave nodes and loads.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidBody {
    pub name: String,
    /// Reference point the translation DOFs move and the rotation turns about.
    pub centre: Vector3<f64>,
    /// Mesh nodes tied to the body (each node to at most one body).
    pub nodes: Vec<usize>,
    pub loads: Vec<PointLoad>,
}

impl RigidBody {
    pub fn new(name: &str, centre: Vector3<f64>, nodes: Vec<usize>) -> Self {
        Self {
            name: name.to_owned(),
            centre,
            nodes,
            loads: Vec::new(),
        }
    }
}

/// A spherical joint: the point `point` (reference) of both bodies coincides,
/// enforced by the penalty `½ k |u_a(p) − u_b(p)|²` (N/m); the joint force is
/// `k` times the (small) separation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphericalJoint {
    pub bodies: [usize; 2],
    pub point: Vector3<f64>,
    pub stiffness: f64,
}

/// The rigid bodies and joints of a model.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RigidBodies {
    pub bodies: Vec<RigidBody>,
    pub joints: Vec<SphericalJoint>,
}

/// Body DOFs of `u`: translation and rotation vector.
fn body_state(u: &[f64], first: usize) -> (Vector3<f64>, Vector3<f64>) {
    (
        Vector3::from_column_slice(&u[first..first + 3]),
        Vector3::from_column_slice(&u[first + 3..first + 6]),
    )
}

fn point_jacobian(theta: &Vector3<f64>, r: &Vector3<f64>) -> PointJacobian {
    let mut g = PointJacobian::zeros();
    g.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&Matrix3::identity());
    g.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&rotate_jacobian(theta, r));
    g
}

/// `Σ_i w_i ∂²u_i/∂q²` of a body-fixed point (only the `θθ` block is nonzero).
fn weighted_hessian(theta: &Vector3<f64>, r: &Vector3<f64>, w: &Vector3<f64>) -> Matrix6 {
    let h = rotate_hessians(theta, r);
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(h[0] * w[0] + h[1] * w[1] + h[2] * w[2]));
    out
}

impl RigidBodies {
    pub fn is_empty(&self) -> bool {
        self.bodies.is_empty()
    }

    /// Global index of DOF `k` (0–2 translation, 3–5 rotation vector) of body
    /// `body` in a mesh of `node_count` nodes.
    pub fn dof(node_count: usize, body: usize, k: usize) -> usize {
        3 * node_count + 6 * body + k
    }

    /// Euclidean norm of all body loads at `λ = 1` (N), a force scale.
    pub fn load_norm(&self) -> f64 {
        let loads = self.bodies.iter().flat_map(|b| b.loads.iter());
        loads.map(|l| l.force.norm_squared()).sum::<f64>().sqrt()
    }

    /// DOFs the bodies add.
    pub fn dof_count(&self) -> usize {
        6 * self.bodies.len()
    }

    /// Displacement (m) of the body-fixed point `point` of body `body`.
    pub fn point_displacement(
        &self,
        node_count: usize,
        body: usize,
        point: &Vector3<f64>,
        u: &[f64],
    ) -> Vector3<f64> {
        let (t, theta) = body_state(u, Self::dof(node_count, body, 0));
        let r = point - self.bodies[body].centre;
        t + rotate(&theta, &r) - r
    }

    /// Body of every mesh node (`None` for free nodes).
    ///
    /// # Panics
    /// If a node is tied to two bodies.
    fn owners(&self, node_count: usize) -> Vec<Option<usize>> {
        let mut owner = vec![None; node_count];
        for (b, body) in self.bodies.iter().enumerate() {
            for &n in &body.nodes {
                assert!(owner[n].is_none(), "node {n} tied to two rigid bodies");
                owner[n] = Some(b);
            }
        }
        owner
    }

    /// DOFs of all slave nodes (held by the solver, set by [`Self::place_slaves`]).
    pub fn slave_dofs(&self) -> Vec<usize> {
        let nodes = self.bodies.iter().flat_map(|b| b.nodes.iter());
        nodes.flat_map(|&n| [3 * n, 3 * n + 1, 3 * n + 2]).collect()
    }

    /// Node groups for the sparsity pattern: every element or `extra` group
    /// (contact pairs) with a slave node, together with the pseudo-nodes of
    /// the bodies it touches; each body's own pseudo-nodes; the two bodies
    /// of each joint.
    pub fn couplings(&self, mesh: &Mesh, extra: &[Vec<usize>]) -> Vec<Vec<usize>> {
        let n = mesh.nodes.len();
        let pseudo = |b: usize| [n + 2 * b, n + 2 * b + 1];
        let owner = self.owners(n);
        let mut groups: Vec<Vec<usize>> =
            (0..self.bodies.len()).map(|b| pseudo(b).to_vec()).collect();
        let elements = (0..mesh.element_count()).map(|e| mesh.element(e));
        for group in elements.chain(extra.iter().map(Vec::as_slice)) {
            let mut touched: Vec<usize> = group.iter().filter_map(|&a| owner[a]).collect();
            if touched.is_empty() {
                continue;
            }
            touched.sort_unstable();
            touched.dedup();
            let mut coupled = group.to_vec();
            coupled.extend(touched.into_iter().flat_map(pseudo));
            groups.push(coupled);
        }
        groups.extend(
            self.joints
                .iter()
                .map(|j| j.bodies.into_iter().flat_map(pseudo).collect()),
        );
        groups
    }

    /// Sets every slave node's displacement from its body's DOFs in `u`.
    pub fn place_slaves(&self, x0: &[Vector3<f64>], u: &mut [f64]) {
        for (b, body) in self.bodies.iter().enumerate() {
            let (t, theta) = body_state(u, Self::dof(x0.len(), b, 0));
            for &a in &body.nodes {
                let r = x0[a] - body.centre;
                let ua = t + rotate(&theta, &r) - r;
                u[3 * a..3 * a + 3].copy_from_slice(ua.as_slice());
            }
        }
    }

    /// Transforms the slave rows and columns of the assembled `residual`
    /// (`f_int + f_c − λ f_ext`) and `tangent` onto the body DOFs and adds
    /// the body loads and joints at load factor `lambda`. The slave rows
    /// keep their nodal values (the forces the bone surface carries); the
    /// solver ignores them as held DOFs.
    pub fn condense(
        &self,
        x0: &[Vector3<f64>],
        u: &[f64],
        lambda: f64,
        residual: &mut [f64],
        tangent: Option<&mut SparseMatrix>,
    ) {
        if self.is_empty() {
            return;
        }
        let n = x0.len();
        let state: Vec<_> = (0..self.bodies.len())
            .map(|b| body_state(u, Self::dof(n, b, 0)))
            .collect();
        let owner = self.owners(n);
        let jacobians: Vec<Option<(usize, PointJacobian)>> = (0..n)
            .map(|a| {
                owner[a].map(|b| {
                    (
                        b,
                        point_jacobian(&state[b].1, &(x0[a] - self.bodies[b].centre)),
                    )
                })
            })
            .collect();
        // Body residuals and the θθ geometric/load stiffness per body.
        let mut forces = vec![Vector6::zeros(); self.bodies.len()];
        let mut stiffness = vec![Matrix6::zeros(); self.bodies.len()];
        for a in 0..n {
            if let Some((b, g)) = &jacobians[a] {
                let ra = Vector3::from_column_slice(&residual[3 * a..3 * a + 3]);
                forces[*b] += g.transpose() * ra;
                let r = x0[a] - self.bodies[*b].centre;
                stiffness[*b] += weighted_hessian(&state[*b].1, &r, &ra);
            }
        }
        for (b, body) in self.bodies.iter().enumerate() {
            for load in &body.loads {
                let r = load.point - body.centre;
                let f = load.force * lambda;
                forces[b] -= point_jacobian(&state[b].1, &r).transpose() * f;
                stiffness[b] -= weighted_hessian(&state[b].1, &r, &f);
            }
        }
        let mut coupled: BTreeMap<(usize, usize), Matrix6> = BTreeMap::new();
        for (b, k) in stiffness.into_iter().enumerate() {
            coupled.insert((b, b), k);
        }
        self.add_joints(x0, u, &state, &mut forces, &mut coupled);
        for (b, f) in forces.iter().enumerate() {
            let first = Self::dof(n, b, 0);
            residual[first..first + 6]
                .iter_mut()
                .zip(f.iter())
                .for_each(|(r, fi)| *r += fi);
        }
        if let Some(k) = tangent {
            transform_tangent(k, n, &jacobians, &mut coupled);
            for ((a, b), block) in coupled {
                let first = coupling_position(k, Self::dof(n, a, 0), Self::dof(n, b, 0));
                let length = k.column_length(Self::dof(n, b, 0));
                for i in 0..6 {
                    for j in 0..6 {
                        k.add_at(first + j * length + i, block[(i, j)]);
                    }
                }
            }
        }
    }

    /// Penalty forces and stiffness of the spherical joints.
    fn add_joints(
        &self,
        x0: &[Vector3<f64>],
        u: &[f64],
        state: &[(Vector3<f64>, Vector3<f64>)],
        forces: &mut [Vector6],
        coupled: &mut BTreeMap<(usize, usize), Matrix6>,
    ) {
        let n = x0.len();
        for joint in &self.joints {
            let [a, b] = joint.bodies;
            let gap = self.point_displacement(n, a, &joint.point, u)
                - self.point_displacement(n, b, &joint.point, u);
            let force = gap * joint.stiffness;
            // Body a sees +force, body b −force; G and H of the joint point.
            let sides = [(a, 1.0), (b, -1.0)].map(|(body, sign)| {
                let r = joint.point - self.bodies[body].centre;
                let theta = &state[body].1;
                (
                    body,
                    sign,
                    point_jacobian(theta, &r),
                    weighted_hessian(theta, &r, &(force * sign)),
                )
            });
            for &(p, sp, gp, hp) in &sides {
                forces[p] += gp.transpose() * force * sp;
                *coupled.entry((p, p)).or_default() += hp;
                for &(q, sq, gq, _) in &sides {
                    *coupled.entry((p, q)).or_default() +=
                        gp.transpose() * gq * (joint.stiffness * sp * sq);
                }
            }
        }
    }
}

/// Storage index of `(row, col)`, the first of a body's six rows or
/// columns: a body's DOFs (its two pseudo-nodes, always coupled together)
/// are consecutive rows of each column and columns of one pattern, so the
/// others lie at `+ i` and `+ j · column length`.
fn coupling_position(k: &SparseMatrix, row: usize, col: usize) -> usize {
    k.position(row, col)
        .expect("rigid-body coupling outside the sparsity pattern")
}

/// `K ← Tᵀ K T` on the slave rows/columns: slave–free entries go to the
/// body rows/columns (`G_aᵀ K_af`, `K_fa G_a`), slave–slave entries into the
/// dense body–body blocks (`G_aᵀ K_ab G_b`). Slave entries stay; the linear
/// solves leave them out as held DOFs.
fn transform_tangent(
    k: &mut SparseMatrix,
    n: usize,
    jacobians: &[Option<(usize, PointJacobian)>],
    coupled: &mut BTreeMap<(usize, usize), Matrix6>,
) {
    let is_slave: Vec<bool> = (0..k.dim())
        .map(|dof| dof < 3 * n && jacobians[dof / 3].is_some())
        .collect();
    let slave = |dof: usize| {
        is_slave[dof]
            .then(|| jacobians[dof / 3].as_ref())
            .flatten()
            .map(|(b, g)| (*b, g.row(dof % 3).transpose()))
    };
    // (body, free DOF, G row · K entry): to the body's rows of a free
    // column, and to the body's columns of a free row.
    let (mut to_rows, mut to_columns) = (Vec::new(), Vec::new());
    k.for_each_mut(|row, col, v| {
        if !(is_slave[row] || is_slave[col]) {
            return;
        }
        let value = *v;
        match (slave(row), slave(col)) {
            (None, None) => {}
            (Some((b, g)), None) => to_rows.push((b, col, g * value)),
            (None, Some((b, g))) => to_columns.push((b, row, g * value)),
            (Some((a, ga)), Some((b, gb))) => {
                *coupled.entry((a, b)).or_default() += ga * gb.transpose() * value;
            }
        }
    });
    for (b, col, values) in to_rows {
        let first = coupling_position(k, RigidBodies::dof(n, b, 0), col);
        (0..6).for_each(|i| k.add_at(first + i, values[i]));
    }
    for (b, row, values) in to_columns {
        let body = RigidBodies::dof(n, b, 0);
        let (first, length) = (coupling_position(k, row, body), k.column_length(body));
        (0..6).for_each(|j| k.add_at(first + j * length, values[j]));
    }
}
