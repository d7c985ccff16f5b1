//! Isoparametric tetrahedra: shape-function gradients and Gauss rules.
//!
//! Natural coordinates `(r, s, t)` with volume coordinates
//! `L1 = 1 − r − s − t, L2 = r, L3 = s, L4 = t`; reference volume 1/6.

use nalgebra::Vector3;

/// A Gauss point: natural coordinates and weight (weights sum to 1/6).
pub struct GaussPoint {
    pub xi: [f64; 3],
    pub weight: f64,
}

/// An isoparametric element with `N` nodes.
pub trait Shape<const N: usize> {
    /// Integration rule.
    const RULE: &'static [GaussPoint];
    /// `N_a` of every node at natural point `xi`.
    fn values(xi: &[f64; 3]) -> [f64; N];
    /// `∂N_a/∂(r, s, t)` of every node at natural point `xi`.
    fn natural_gradients(xi: &[f64; 3]) -> [Vector3<f64>; N];
}

/// Gradients `∇L_k` of the four volume coordinates.
const VOLUME_COORD_GRADIENTS: [[f64; 3]; 4] = [
    [-1.0, -1.0, -1.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
];

fn volume_coordinates(xi: &[f64; 3]) -> [f64; 4] {
    [1.0 - xi[0] - xi[1] - xi[2], xi[0], xi[1], xi[2]]
}

fn grad_l(k: usize) -> Vector3<f64> {
    Vector3::from(VOLUME_COORD_GRADIENTS[k])
}

/// Linear 4-node tetrahedron (CalculiX C3D4), one-point rule (exact).
pub struct Tet4;

impl Shape<4> for Tet4 {
    const RULE: &'static [GaussPoint] = &[GaussPoint {
        xi: [0.25, 0.25, 0.25],
        weight: 1.0 / 6.0,
    }];

    fn values(xi: &[f64; 3]) -> [f64; 4] {
        volume_coordinates(xi)
    }

    fn natural_gradients(_xi: &[f64; 3]) -> [Vector3<f64>; 4] {
        [grad_l(0), grad_l(1), grad_l(2), grad_l(3)]
    }
}

/// Quadratic 10-node tetrahedron (CalculiX/Abaqus C3D10 node order: corners
/// 1–4, then mid-edge nodes 1-2, 2-3, 3-1, 1-4, 2-4, 3-4), 4-point rule
/// (degree 2) as in CalculiX C3D10.
pub struct Tet10;

/// Corner pairs `(p, q)` of the mid-edge nodes 5–10.
pub const TET10_EDGES: [(usize, usize); 6] = [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)];

const GAUSS_A: f64 = 0.585_410_196_624_968_5; // (5 + 3√5)/20
const GAUSS_B: f64 = 0.138_196_601_125_010_5; // (5 − √5)/20

impl Shape<10> for Tet10 {
    const RULE: &'static [GaussPoint] = &[
        GaussPoint {
            xi: [GAUSS_B, GAUSS_B, GAUSS_B],
            weight: 1.0 / 24.0,
        },
        GaussPoint {
            xi: [GAUSS_A, GAUSS_B, GAUSS_B],
            weight: 1.0 / 24.0,
        },
        GaussPoint {
            xi: [GAUSS_B, GAUSS_A, GAUSS_B],
            weight: 1.0 / 24.0,
        },
        GaussPoint {
            xi: [GAUSS_B, GAUSS_B, GAUSS_A],
            weight: 1.0 / 24.0,
        },
    ];

    /// Corners `N = L(2L − 1)`, mid-edge `N = 4 L_p L_q`.
    fn values(xi: &[f64; 3]) -> [f64; 10] {
        let l = volume_coordinates(xi);
        let mut n = [0.0; 10];
        for k in 0..4 {
            n[k] = l[k] * (2.0 * l[k] - 1.0);
        }
        for (e, &(p, q)) in TET10_EDGES.iter().enumerate() {
            n[4 + e] = 4.0 * l[p] * l[q];
        }
        n
    }

    fn natural_gradients(xi: &[f64; 3]) -> [Vector3<f64>; 10] {
        let l = volume_coordinates(xi);
        let mut g = [Vector3::zeros(); 10];
        for k in 0..4 {
            g[k] = grad_l(k) * (4.0 * l[k] - 1.0);
        }
        for (e, &(p, q)) in TET10_EDGES.iter().enumerate() {
            g[4 + e] = (grad_l(q) * l[p] + grad_l(p) * l[q]) * 4.0;
        }
        g
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Shape-function values are Kronecker deltas at the nodes and their
    /// central differences reproduce the analytic gradients.
    #[test]
    fn values_interpolate_nodes_and_match_gradients() {
        let corners = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let mut nodes = corners.to_vec();
        nodes.extend(
            TET10_EDGES
                .iter()
                .map(|&(p, q)| [0, 1, 2].map(|d| 0.5 * (corners[p][d] + corners[q][d]))),
        );
        for (a, xi) in nodes.iter().enumerate() {
            let n = Tet10::values(xi);
            assert!(n
                .iter()
                .enumerate()
                .all(|(b, &v)| (v - f64::from(a == b)).abs() < 1e-15));
        }
        let xi = [0.15, 0.3, 0.2];
        let h = 1e-6;
        let g = Tet10::natural_gradients(&xi);
        for d in 0..3 {
            let (mut plus, mut minus) = (xi, xi);
            plus[d] += h;
            minus[d] -= h;
            let (np, nm) = (Tet10::values(&plus), Tet10::values(&minus));
            for a in 0..10 {
                assert!(((np[a] - nm[a]) / (2.0 * h) - g[a][d]).abs() < 1e-9);
            }
        }
    }

    /// Shape functions sum to one, so their gradients sum to zero; the rules
    /// integrate the reference volume 1/6.
    #[test]
    fn partition_of_unity_and_rule_weights() {
        for p in Tet10::RULE {
            let sum = Tet10::natural_gradients(&p.xi)
                .iter()
                .fold(Vector3::zeros(), |a, g| a + g);
            assert!(sum.norm() < 1e-14);
        }
        let sum4 = Tet4::natural_gradients(&[0.1, 0.2, 0.3])
            .iter()
            .fold(Vector3::zeros(), |a, g| a + g);
        assert!(sum4.norm() < 1e-14);
        for p in Tet10::RULE {
            assert!((Tet10::values(&p.xi).iter().sum::<f64>() - 1.0).abs() < 1e-15);
        }
        for rule in [Tet4::RULE, Tet10::RULE] {
            assert!((rule.iter().map(|p| p.weight).sum::<f64>() - 1.0 / 6.0).abs() < 1e-15);
        }
    }
}
