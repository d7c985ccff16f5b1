//! Element quality of tetrahedra, measured on their corners: dihedral angles
//! (small ones stiffen and ill-condition the tangent, large ones degrade
//! gradients) and the radius ratio `ρ = 3 r_in / R_circ` (1 for a regular
//! tetrahedron, → 0 for slivers).

use super::Mesh;
use nalgebra::{Matrix3, Vector3};

/// Worst and mean quality over a mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QualityReport {
    /// Smallest dihedral angle of any element (degrees).
    pub min_dihedral_deg: f64,
    /// Largest dihedral angle of any element (degrees).
    pub max_dihedral_deg: f64,
    /// Smallest radius ratio and the element that has it.
    pub min_radius_ratio: f64,
    pub worst_element: usize,
    /// Mean radius ratio.
    pub mean_radius_ratio: f64,
}

/// The six dihedral angles (rad) of a tetrahedron with corners `x`.
pub fn dihedral_angles(x: &[Vector3<f64>; 4]) -> [f64; 6] {
    const EDGES: [(usize, usize, usize, usize); 6] = [
        (0, 1, 2, 3),
        (0, 2, 1, 3),
        (0, 3, 1, 2),
        (1, 2, 0, 3),
        (1, 3, 0, 2),
        (2, 3, 0, 1),
    ];
    // Angle at edge (a, b) between the faces through c and through d.
    EDGES.map(|(a, b, c, d)| {
        let e = (x[b] - x[a]).normalize();
        let along = |v: Vector3<f64>| v - e * e.dot(&v);
        along(x[c] - x[a]).angle(&along(x[d] - x[a]))
    })
}

/// Radius ratio `3 r_in / R_circ` of a tetrahedron with corners `x`.
pub fn radius_ratio(x: &[Vector3<f64>; 4]) -> f64 {
    let (a, b, c) = (x[1] - x[0], x[2] - x[0], x[3] - x[0]);
    let volume = a.cross(&b).dot(&c).abs() / 6.0;
    let area =
        |p: Vector3<f64>, q: Vector3<f64>, r: Vector3<f64>| 0.5 * (q - p).cross(&(r - p)).norm();
    let surface = area(x[0], x[1], x[2])
        + area(x[0], x[1], x[3])
        + area(x[0], x[2], x[3])
        + area(x[1], x[2], x[3]);
    let r_in = 3.0 * volume / surface;
    // Circumcentre c (relative to x0): 2 (x_k − x0)·c = |x_k − x0|².
    let m = Matrix3::from_rows(&[a.transpose(), b.transpose(), c.transpose()]) * 2.0;
    let rhs = Vector3::new(a.norm_squared(), b.norm_squared(), c.norm_squared());
    match m.lu().solve(&rhs) {
        Some(centre) => 3.0 * r_in / centre.norm(),
        None => 0.0, // flat element
    }
}

/// Quality report of a mesh (corner nodes only).
///
/// # Panics
/// If the mesh has no elements.
pub fn report(mesh: &Mesh) -> QualityReport {
    assert!(mesh.element_count() > 0, "quality of an empty mesh");
    let mut r = QualityReport {
        min_dihedral_deg: f64::INFINITY,
        max_dihedral_deg: 0.0,
        min_radius_ratio: f64::INFINITY,
        worst_element: 0,
        mean_radius_ratio: 0.0,
    };
    for e in 0..mesh.element_count() {
        let c = mesh.element(e);
        let x = [0, 1, 2, 3].map(|k| mesh.nodes[c[k]]);
        for angle in dihedral_angles(&x).map(f64::to_degrees) {
            r.min_dihedral_deg = r.min_dihedral_deg.min(angle);
            r.max_dihedral_deg = r.max_dihedral_deg.max(angle);
        }
        let rho = radius_ratio(&x);
        if rho < r.min_radius_ratio {
            r.min_radius_ratio = rho;
            r.worst_element = e;
        }
        r.mean_radius_ratio += rho / mesh.element_count() as f64;
    }
    r
}
