//! Buttocks geometry tests: the voxel mesher against an analytic volume,
//! the buttocks mesh against a finer quadrature of its own shape, bone
//! surfaces present, counts and quality reproducible.

use super::*;
use crate::pressure::mesh::quality;

fn mesh_volume(mesh: &Mesh) -> f64 {
    (0..mesh.element_count())
        .map(|e| mesh.corner_volume(e))
        .sum()
}

#[test]
fn gamma_matches_known_values() {
    assert!((gamma(1.0) - 1.0).abs() < 1e-14);
    assert!((gamma(1.5) - 0.5 * std::f64::consts::PI.sqrt()).abs() < 1e-14);
    assert!((gamma(4.0) - 6.0).abs() < 1e-13);
}

/// A superellipsoid (e = 2.5) meshed with 1/12 of its smallest semi-axis:
/// the staircase volume is within 1 % of `8abc Γ(1+1/e)³/Γ(1+3/e)`, and an
/// ellipsoid's formula reduces to `4π abc/3`.
#[test]
fn voxel_mesh_of_a_superellipsoid_has_its_analytic_volume() {
    let ellipsoid = Superellipsoid::new([0.0; 3], [0.1, 0.08, 0.06], 2.0);
    let exact = 4.0 / 3.0 * std::f64::consts::PI * 0.1 * 0.08 * 0.06;
    assert!((ellipsoid.volume() - exact).abs() < 1e-12 * exact);
    let shape = Superellipsoid::new([0.0; 3], [0.1, 0.08, 0.06], 2.5);
    let h = 0.005;
    let grid = VoxelGrid {
        origin: Vector3::new(-0.1, -0.08, -0.06),
        size: h,
        cells: [40, 32, 24],
    };
    let mesh = voxel_mesh(grid, &[], |p| {
        if shape.level(&p) <= 0.0 {
            Voxel::Tissue
        } else {
            Voxel::Outside
        }
    });
    let (v, exact) = (mesh_volume(&mesh), shape.volume());
    eprintln!("superellipsoid: mesh {v:.6e} m³, analytic {exact:.6e} m³");
    assert!((v / exact - 1.0).abs() < 0.01, "{v} vs {exact}");
    assert!(mesh.face_sets["skin"].len() > 0);
}

/// The 10 mm buttocks mesh: tissue volume within 2 % of a 2.5 mm midpoint
/// quadrature of the same classification, all bone surfaces and cuts
/// present, counts fixed (deterministic mesher); snapping keeps every
/// dihedral angle at or above 15° and puts most skin nodes on the skin.
#[test]
fn buttocks_mesh_matches_its_shape_and_is_reproducible() {
    let geometry = ButtocksGeometry::new(ButtocksParameters::default());
    let h = 0.01;
    let mesh = geometry.mesh(h);
    let grid = geometry.grid(h);
    let fine = 4;
    let dv = (h / fine as f64).powi(3);
    let mut reference = 0.0;
    for k in 0..grid.cells[2] * fine {
        for j in 0..grid.cells[1] * fine {
            for i in 0..grid.cells[0] * fine {
                let p = grid.origin
                    + Vector3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5)
                        * (h / fine as f64);
                if geometry.classify(&p) == Voxel::Tissue {
                    reference += dv;
                }
            }
        }
    }
    let v = mesh_volume(&mesh);
    let q = quality::report(&mesh);
    let set_sizes: Vec<(String, usize)> = mesh
        .node_sets
        .iter()
        .map(|(k, v)| (k.clone(), v.len()))
        .collect();
    eprintln!(
        "buttocks 10 mm: {} nodes, {} elements, tissue {v:.5} m³ (quadrature {reference:.5}), \
         dihedral {:.1}–{:.1}°, radius ratio ≥ {:.3}, sets {set_sizes:?}",
        mesh.nodes.len(),
        mesh.element_count(),
        q.min_dihedral_deg,
        q.max_dihedral_deg,
        q.min_radius_ratio
    );
    assert!((v / reference - 1.0).abs() < 0.02, "{v} vs {reference}");
    for name in BONES.iter().chain(&["skin", "z+", "y+"]) {
        assert!(
            !mesh.node_sets.get(*name).map_or(true, Vec::is_empty),
            "{name} empty"
        );
    }
    let skin = &mesh.node_sets["skin"];
    let on_skin = skin
        .iter()
        .filter(|&&n| geometry.skin_level(&mesh.nodes[n]).abs() < 1e-6)
        .count();
    eprintln!(
        "skin nodes on the skin surface: {on_skin} of {}",
        skin.len()
    );
    assert!(q.min_dihedral_deg >= 15.0 - 1e-9, "{q:?}");
    assert!(on_skin > 7 * skin.len() / 10, "{on_skin} of {}", skin.len());
    assert_eq!((mesh.nodes.len(), mesh.element_count()), (20_304, 98_688));
}
