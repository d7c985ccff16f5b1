//! Procedural seated buttocks–thigh geometry and its voxel mesh: a stand-in
//! for the thesis's PMHS-derived geometry (§5.2.1: 78-year-old male, 80 kg,
//! 1.73 m) built from superellipsoids, with the bones the thesis models as
//! rigid (§5.2.3): iliac/ischial block with two ischial tuberosities,
//! sacrum/coccyx and two femora.
//!
//! Frame (m): `x` lateral (left negative), `y` anterior, `z` up; the seat
//! plane is `z = 0`, the origin lies midway between the ischial
//! tuberosities. The model is cut at `z = top` (the trunk above is a load,
//! not tissue) and at `y = thigh_length` (the knees are not modelled).

#[cfg(test)]
mod tests;

use super::mesh::snap::{snap_to_surfaces, ImplicitSurface, SnapSettings};
use super::mesh::{voxel_mesh, Mesh, Voxel, VoxelGrid};
use nalgebra::Vector3;

/// `Σ |(p − c)_i / a_i|^e ≤ 1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Superellipsoid {
    pub centre: Vector3<f64>,
    pub semi_axes: Vector3<f64>,
    pub exponent: f64,
}

impl Superellipsoid {
    fn new(centre: [f64; 3], semi_axes: [f64; 3], exponent: f64) -> Self {
        Self {
            centre: centre.into(),
            semi_axes: semi_axes.into(),
            exponent,
        }
    }

    /// Negative inside, zero on the surface.
    pub fn level(&self, p: &Vector3<f64>) -> f64 {
        let d = (p - self.centre).component_div(&self.semi_axes);
        d.iter().map(|x| x.abs().powf(self.exponent)).sum::<f64>() - 1.0
    }

    /// `8 a b c Γ(1 + 1/e)³ / Γ(1 + 3/e)`.
    pub fn volume(&self) -> f64 {
        let e = self.exponent;
        8.0 * self.semi_axes.product() * gamma(1.0 + 1.0 / e).powi(3) / gamma(1.0 + 3.0 / e)
    }
}

/// Γ(x) for `x ∈ [1, 4]` by the Lanczos approximation (g = 7, 9 terms;
/// relative error ≈ 1e-15).
fn gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    let z = x - 1.0;
    let t = z + G + 0.5;
    let sum: f64 = C[0] + (1..9).map(|k| C[k] / (z + k as f64)).sum::<f64>();
    (2.0 * std::f64::consts::PI).sqrt() * t.powf(z + 0.5) * (-t).exp() * sum
}

/// Anthropometry of the geometry (m), 50th-percentile adult male defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ButtocksParameters {
    /// Distance between the ischial tuberosity centres. Adult male
    /// bi-ischial distances in seated-pressure and pelvimetry studies lie
    /// around 100–130 mm; 112 mm is used.
    pub tuberosity_spacing: f64,
    /// Seated hip breadth: 360 mm, the 50th-percentile British male of
    /// Pheasant, *Bodyspace* (2nd ed., 1996), Table 10.1.
    pub hip_breadth: f64,
    /// Thigh thickness (thigh clearance): 160 mm, Pheasant (1996) as above.
    pub thigh_thickness: f64,
    /// Unloaded soft tissue between the tuberosities and the skin: 39 mm,
    /// the 38.8 mm before loading of the PIPER adult comfort model (Liu,
    /// Beillas, Ding & Wang, *Front. Bioeng. Biotechnol.* 11:1170768, 2023,
    /// Table 4; 15.4 mm loaded). Seated MRI on foam measures the loaded
    /// thickness: 5.6–32.1 mm (Sonenblum et al., *J. Tissue Viability* 29,
    /// 2020).
    pub tissue_under_tuberosities: f64,
    /// Height of the upper cut above the seat (m); the trunk above it is
    /// represented by the pelvis body's load.
    pub top: f64,
    /// Modelled thigh length ahead of the tuberosities (m); the buttock–knee
    /// length of the 50th-percentile male is ≈ 595 mm (Pheasant 1996), of
    /// which the part carried by a cushion is kept.
    pub thigh_length: f64,
}

impl ButtocksParameters {
    /// The 50th-percentile male of the field docs.
    pub const DEFAULT: Self = Self {
        tuberosity_spacing: 0.112,
        hip_breadth: 0.36,
        thigh_thickness: 0.16,
        tissue_under_tuberosities: 0.039,
        top: 0.15,
        thigh_length: 0.30,
    };
}

impl ButtocksParameters {
    /// These parameters with the one named `name` (a field name) set to
    /// `metres`.
    pub fn with(self, name: &str, metres: f64) -> Result<Self, String> {
        if !(metres.is_finite() && metres > 0.0) {
            return Err(format!("{name} = {metres}: a length must be a finite number of metres > 0"));
        }
        let mut p = self;
        let field = match name {
            "tuberosity_spacing" => &mut p.tuberosity_spacing,
            "hip_breadth" => &mut p.hip_breadth,
            "thigh_thickness" => &mut p.thigh_thickness,
            "tissue_under_tuberosities" => &mut p.tissue_under_tuberosities,
            "top" => &mut p.top,
            "thigh_length" => &mut p.thigh_length,
            _ => return Err(format!("no anthropometric parameter {name} (tuberosity_spacing, hip_breadth, thigh_thickness, tissue_under_tuberosities, top, thigh_length)")),
        };
        *field = metres;
        Ok(p)
    }
}

impl Default for ButtocksParameters {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Names of the bones, in [`Voxel::Body`] order.
pub const BONES: [&str; 4] = ["pelvis", "sacrum", "femur_left", "femur_right"];

/// The shapes derived from [`ButtocksParameters`].
#[derive(Clone, Debug, PartialEq)]
pub struct ButtocksGeometry {
    pub parameters: ButtocksParameters,
    /// Skin: buttock lobes and thighs, united.
    pub skin: Vec<Superellipsoid>,
    /// Shapes of each bone of [`BONES`], united per bone.
    pub bones: [Vec<Superellipsoid>; 4],
    /// Hip joint centres (left, right).
    pub hip_centres: [Vector3<f64>; 2],
}

impl ButtocksGeometry {
    /// Builds the shapes. Proportions that the parameters do not fix
    /// (lobe depth, bone sizes) are set for an adult male pelvis and scale
    /// with the hip breadth.
    pub fn new(p: ButtocksParameters) -> Self {
        let s = p.hip_breadth / 0.36;
        let lobe = [p.hip_breadth / 4.0, 0.12 * s, 0.14 * s];
        let thigh_half_width = 0.075 * s;
        let thigh_x = p.hip_breadth / 2.0 - thigh_half_width;
        let half_thigh = p.thigh_thickness / 2.0;
        let skin = [-1.0, 1.0]
            .into_iter()
            .flat_map(|side: f64| {
                [
                    Superellipsoid::new([side * lobe[0], -0.02 * s, lobe[2]], lobe, 2.5),
                    Superellipsoid::new(
                        [side * thigh_x, 0.15 * s, half_thigh],
                        [thigh_half_width, 0.35 * s, half_thigh],
                        2.5,
                    ),
                ]
            })
            .collect();
        // Tuberosity bumps whose lowest point lies `tissue_under_tuberosities`
        // above the seat, under a rounded iliac/ischial block.
        let it_half_height = 0.025 * s;
        let it_z = p.tissue_under_tuberosities + it_half_height;
        let x_it = p.tuberosity_spacing / 2.0;
        let mut pelvis: Vec<_> = [-x_it, x_it]
            .map(|x| {
                Superellipsoid::new([x, 0.0, it_z], [0.015 * s, 0.03 * s, it_half_height], 2.0)
            })
            .to_vec();
        let block_bottom = it_z + 0.5 * it_half_height;
        pelvis.push(Superellipsoid::new(
            [0.0, -0.01 * s, block_bottom + 0.06 * s],
            [0.09 * s, 0.07 * s, 0.06 * s],
            4.0,
        ));
        let sacrum = vec![Superellipsoid::new(
            [0.0, -0.085 * s, block_bottom + 0.04 * s],
            [0.025 * s, 0.025 * s, 0.05 * s],
            2.0,
        )];
        let hip_x = 0.085 * s;
        let hip_centres = [-hip_x, hip_x].map(|x| Vector3::new(x, 0.0, half_thigh + 0.01 * s));
        let femur = |x: f64| {
            vec![
                Superellipsoid::new([x, 0.0, half_thigh + 0.01 * s], [0.024 * s; 3], 2.0),
                Superellipsoid::new(
                    [x, 0.17 * s, half_thigh],
                    [0.014 * s, 0.2 * s, 0.014 * s],
                    2.0,
                ),
            ]
        };
        Self {
            parameters: p,
            skin,
            bones: [pelvis, sacrum, femur(-hip_x), femur(hip_x)],
            hip_centres,
        }
    }

    /// Whether `p` lies inside the skin (the cuts are the grid's bounds).
    pub fn inside_skin(&self, p: &Vector3<f64>) -> bool {
        self.skin.iter().any(|s| s.level(p) <= 0.0)
    }

    /// Classification of a point: outside, a bone (first in [`BONES`] order
    /// that contains it) or tissue.
    pub fn classify(&self, p: &Vector3<f64>) -> Voxel {
        if !self.inside_skin(p) {
            return Voxel::Outside;
        }
        match self
            .bones
            .iter()
            .position(|b| b.iter().any(|s| s.level(p) <= 0.0))
        {
            Some(bone) => Voxel::Body(bone),
            None => Voxel::Tissue,
        }
    }

    /// Grid of cubic cells of edge `size` covering the cut body.
    pub fn grid(&self, size: f64) -> VoxelGrid {
        let (lo, hi) = self.skin.iter().fold(
            (
                Vector3::repeat(f64::INFINITY),
                Vector3::repeat(f64::NEG_INFINITY),
            ),
            |(lo, hi), s| {
                (
                    lo.inf(&(s.centre - s.semi_axes)),
                    hi.sup(&(s.centre + s.semi_axes)),
                )
            },
        );
        let lo = Vector3::new(lo.x, lo.y, 0.0);
        let hi = Vector3::new(
            hi.x,
            hi.y.min(self.parameters.thigh_length),
            self.parameters.top,
        );
        // Whole cells, centred laterally, one empty cell of padding outside
        // the skin (below the seat too), so every free surface is "skin";
        // the thigh cut on a cell face, the top cut snapped to one.
        let count = |d: f64| (d / size).ceil() as usize + 2;
        let layers = ((hi.z / size).round() as usize).max(1) + 1;
        let cells = [count(hi.x - lo.x), count(hi.y - lo.y) - 1, layers];
        let origin = Vector3::new(
            0.5 * (lo.x + hi.x) - 0.5 * cells[0] as f64 * size,
            hi.y - cells[1] as f64 * size,
            -size,
        );
        VoxelGrid {
            origin,
            size,
            cells,
        }
    }

    /// Lowest point of the sacrum/coccyx shape (m).
    pub fn coccyx_tip(&self) -> Vector3<f64> {
        let sacrum = &self.bones[1][0];
        sacrum.centre - Vector3::z() * sacrum.semi_axes.z
    }

    /// Level of the skin (union of its shapes: the smallest level).
    pub fn skin_level(&self, p: &Vector3<f64>) -> f64 {
        union_level(&self.skin, p)
    }

    /// TET4 voxel mesh with element size `size` (m): one soft-tissue region,
    /// bone node/face sets named as [`BONES`], `"skin"`, and the
    /// cut planes `"z+"` (top, at `top` rounded to whole cells) and `"y+"`
    /// (thighs). Skin and bone nodes are snapped onto the shapes' surfaces
    /// ([`snap_to_surfaces`]), cut-plane nodes stay in their planes.
    pub fn mesh(&self, size: f64) -> Mesh {
        let mut mesh = voxel_mesh(self.grid(size), &BONES, |p| self.classify(&p));
        let skin = |p: &Vector3<f64>| self.skin_level(p);
        let bone_levels: Vec<_> = self
            .bones
            .iter()
            .map(|b| move |p: &Vector3<f64>| union_level(b, p))
            .collect();
        let mut surfaces = vec![ImplicitSurface {
            node_set: "skin",
            level: &skin,
        }];
        surfaces.extend(
            BONES
                .iter()
                .zip(&bone_levels)
                .map(|(name, level)| ImplicitSurface {
                    node_set: name,
                    level: level as &dyn Fn(&Vector3<f64>) -> f64,
                }),
        );
        snap_to_surfaces(
            &mut mesh,
            size,
            &surfaces,
            &[("z+", 2), ("y+", 1)],
            SnapSettings::default(),
        );
        mesh
    }
}

fn union_level(shapes: &[Superellipsoid], p: &Vector3<f64>) -> f64 {
    shapes
        .iter()
        .map(|s| s.level(p))
        .fold(f64::INFINITY, f64::min)
}
