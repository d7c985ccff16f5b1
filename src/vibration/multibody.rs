//! A planar multibody system in the frame of a moving floor, MADYMO-style
//! (thesis §4.2.1): rigid bodies joined by spring–dampers with translational and
//! rotational resistance ("bushings"), and contact points on bodies that
//! penetrate seat surfaces. The floor may heave, surge and pitch; bodies are
//! integrated relative to it, with the inertial loads of its motion.
//!
//! State `y = [q, v, φ, φ̇]`: `(x, z, θ)` and their rates for every free body,
//! then the floor pitch angle and rate.

use super::contact::{ContactLaw, TurningPoint};
use super::planar::{cross_y, moment_y, rotate, Pose, Rotation, Vec2};

#[derive(Clone, Debug)]
pub struct Body {
    pub name: String,
    pub mass_kg: f64,
    pub inertia_kg_m2: f64,
    /// A fixed body moves with the floor (a rigid seat, a locked suspension).
    pub fixed: bool,
    pub pose0: Pose,
}

/// A spring–damper between two bodies, or a body and the floor (`parent: None`),
/// with its axes turned `axis_angle` from the parent's (the spine's local axes
/// of thesis Figure 4.7: x anterior, z along the spine).
#[derive(Clone, Debug)]
pub struct Bushing {
    pub name: String,
    pub parent: Option<usize>,
    pub child: usize,
    pub parent_point: Vec2,
    pub child_point: Vec2,
    pub axis_angle: f64,
    /// `axis_angle` as a rotation.
    pub axes: Rotation,
    /// Child angle minus parent angle at which the joint carries no moment.
    pub neutral_angle: f64,
    /// Along x, along z (N/m), about y (N·m/rad).
    pub stiffness: [f64; 3],
    pub damping: [f64; 3],
}

/// How a contact point's soft tissue responds (per unit area).
#[derive(Clone, Debug)]
pub struct Tissue {
    pub name: String,
    pub law: ContactLaw,
    pub damping_n_s_per_m3: f64,
}

/// A stretch of a seat surface with its own properties; `laws[t]` and
/// `damping[t]` are the series combination with tissue `t`.
#[derive(Clone, Debug)]
pub struct SurfaceZone {
    pub from_m: f64,
    pub to_m: f64,
    pub width_fraction: f64,
    pub laws: Vec<ContactLaw>,
    pub damping_n_s_per_m3: Vec<f64>,
}

/// A straight seat surface on a body (or the floor): from `origin` along
/// `tangent` for `length_m`, with `normal` pointing out of the seat.
#[derive(Clone, Debug)]
pub struct Surface {
    pub name: String,
    pub body: Option<usize>,
    pub origin: Vec2,
    pub tangent: Vec2,
    pub normal: Vec2,
    pub length_m: f64,
    pub friction: f64,
    pub zones: Vec<SurfaceZone>,
}

#[derive(Clone, Debug)]
pub struct ContactPoint {
    pub body: usize,
    pub point: Vec2,
    pub area_m2: f64,
    pub tissue: usize,
    pub surface: usize,
}

/// The floor's motion: acceleration of its origin in its own axes, pitch acceleration.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FloorInput {
    pub acc: Vec2,
    pub pitch_acc: f64,
}

/// What each contact point remembers: its deepest penetration in the current
/// contact (hysteresis) and where its friction spring is relaxed (stick).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ContactMemory {
    pub d_max: Vec<f64>,
    pub anchor: Vec<f64>,
}

/// Contact as it acts while settling (loading curves only, thesis §4.2.3) or
/// while vibrating.
#[derive(Clone, Copy)]
pub enum Hysteresis<'a> {
    Settling(&'a ContactMemory),
    Active(&'a ContactMemory),
}

impl Hysteresis<'_> {
    fn memory(&self) -> &ContactMemory {
        match self {
            Hysteresis::Settling(m) | Hysteresis::Active(m) => m,
        }
    }
}

/// Loads found in one evaluation, for outputs.
#[derive(Clone, Debug, Default)]
pub struct Loads {
    /// Per bushing, in its axes: `[F_x, F_z, M_y]` it carries, positive when the
    /// child is displaced forward, pulled away, flexed (tension positive).
    pub bushing: Vec<[f64; 3]>,
    /// Per body: the resultant of everything but gravity and floor inertia.
    pub force: Vec<Vec2>,
    pub moment: Vec<f64>,
    /// Per surface: force of the occupant on it, in floor axes.
    pub surface_force: Vec<Vec2>,
    /// Pitch moment about the floor origin of the contact forces on the floor's
    /// own surfaces (the feet), from the floor on the occupant.
    pub floor_contact_moment: f64,
    /// Per contact point: penetration, position along the surface, normal force
    /// and the friction spring's unclipped force.
    pub contact: Vec<[f64; 4]>,
    /// Per contact point and zone of its surface (from `System::first_zone_slot`):
    /// the contact law's turning point, kept between evaluations (it moves only
    /// with the contact memory). One flat list, as loads are cloned at every
    /// communication step.
    turning: Vec<TurningPoint>,
    /// Kinematics of the state last evaluated, kept to save allocations and
    /// for outputs of that state.
    kinematics: Kinematics,
}

impl Loads {
    /// Poses and velocities at the state these loads were found for.
    pub fn kinematics(&self) -> &Kinematics {
        &self.kinematics
    }
}

/// Friction of skin and clothing on the cover before it slides: a tangential
/// spring–damper per unit area (N/m per m², N·s/m per m²), limited to μN.
const STICK_STIFFNESS_N_PER_M3: f64 = 1.0e6;
const STICK_DAMPING_N_S_PER_M3: f64 = 2.0e3;

#[derive(Clone, Debug)]
pub struct System {
    pub bodies: Vec<Body>,
    pub bushings: Vec<Bushing>,
    pub tissues: Vec<Tissue>,
    pub surfaces: Vec<Surface>,
    pub contacts: Vec<ContactPoint>,
    pub gravity_m_per_s2: f64,
    /// Free bodies' offset in `q`; `None` for fixed bodies.
    dof: Vec<Option<usize>>,
    n_free: usize,
    /// Per contact point: where the slots of its surface's zones start in `Loads::turning`.
    first_zone_slot: Vec<usize>,
    /// Per body: `1/m` and `1/I`, so that the equations of motion multiply instead of divide.
    inverse_mass: Vec<f64>,
    inverse_inertia: Vec<f64>,
}

/// Poses and velocities of all bodies at one state.
#[derive(Clone, Debug, Default)]
pub struct Kinematics {
    pose: Vec<Pose>,
    rotation: Vec<Rotation>,
    velocity: Vec<Vec2>,
    rate: Vec<f64>,
    /// Per surface: origin, tangent and normal in floor axes.
    surface: Vec<[Vec2; 3]>,
}

impl Kinematics {
    #[inline]
    fn point(&self, b: usize, local: Vec2) -> Vec2 {
        self.pose[b].position + self.rotation[b].apply(local)
    }
}

impl System {
    pub fn new(bodies: Vec<Body>, bushings: Vec<Bushing>, tissues: Vec<Tissue>, surfaces: Vec<Surface>, contacts: Vec<ContactPoint>, gravity_m_per_s2: f64) -> System {
        let mut n_free = 0;
        let dof = bodies
            .iter()
            .map(|b| {
                (!b.fixed).then(|| {
                    n_free += 1;
                    3 * (n_free - 1)
                })
            })
            .collect();
        let first_zone_slot = contacts
            .iter()
            .scan(0, |next, c| {
                let first = *next;
                *next += surfaces[c.surface].zones.len();
                Some(first)
            })
            .collect();
        let inverse_mass = bodies.iter().map(|b| 1.0 / b.mass_kg).collect();
        let inverse_inertia = bodies.iter().map(|b| 1.0 / b.inertia_kg_m2).collect();
        System { bodies, bushings, tissues, surfaces, contacts, gravity_m_per_s2, dof, n_free, first_zone_slot, inverse_mass, inverse_inertia }
    }

    pub fn n_dof(&self) -> usize {
        3 * self.n_free
    }

    /// Length of the state vector.
    pub fn n_state(&self) -> usize {
        2 * self.n_dof() + 2
    }

    /// Offset of free body `b` in `q`.
    pub fn dof_of(&self, b: usize) -> Option<usize> {
        self.dof[b]
    }

    pub fn body(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    pub fn bushing(&self, name: &str) -> Option<usize> {
        self.bushings.iter().position(|b| b.name == name)
    }

    /// The state of every body at its reference pose, at rest.
    pub fn reference_state(&self) -> Vec<f64> {
        let mut y = vec![0.0; self.n_state()];
        for (b, dof) in self.bodies.iter().zip(&self.dof) {
            if let Some(i) = dof {
                y[*i..*i + 3].copy_from_slice(&[b.pose0.position.x, b.pose0.position.y, b.pose0.angle]);
            }
        }
        y
    }

    pub fn kinematics(&self, y: &[f64]) -> Kinematics {
        let mut k = Kinematics::default();
        self.kinematics_into(y, &mut k);
        k
    }

    fn kinematics_into(&self, y: &[f64], k: &mut Kinematics) {
        let nv = self.n_dof();
        // Each list is refilled by one `extend` over the bodies, which reserves
        // once and writes without growing, instead of a push per body and list.
        k.pose.clear();
        k.pose.extend(self.bodies.iter().zip(&self.dof).map(|(b, dof)| match dof {
            Some(i) => Pose { position: Vec2::new(y[*i], y[i + 1]), angle: y[i + 2] },
            None => b.pose0,
        }));
        k.velocity.clear();
        k.velocity.extend(self.dof.iter().map(|dof| dof.map_or(Vec2::zeros(), |i| Vec2::new(y[nv + i], y[nv + i + 1]))));
        k.rate.clear();
        k.rate.extend(self.dof.iter().map(|dof| dof.map_or(0.0, |i| y[nv + i + 2])));
        k.rotation.clear();
        k.rotation.extend(k.pose.iter().map(|p| Rotation::new(p.angle)));
        k.surface.clear();
        for surface in &self.surfaces {
            let (sp, sr, _, _) = Self::frame(k, surface.body);
            k.surface.push([sp.position + sr.apply(surface.origin), sr.apply(surface.tangent), sr.apply(surface.normal)]);
        }
    }

    /// Pose, rotation, velocity and rate of body `b` (the floor for `None`).
    #[inline]
    fn frame(k: &Kinematics, b: Option<usize>) -> (Pose, Rotation, Vec2, f64) {
        b.map_or((Pose::ORIGIN, Rotation::IDENTITY, Vec2::zeros(), 0.0), |i| (k.pose[i], k.rotation[i], k.velocity[i], k.rate[i]))
    }

    /// Material velocity of the point at frame position `p` on body `b`.
    #[inline]
    fn point_velocity(k: &Kinematics, b: Option<usize>, p: Vec2) -> Vec2 {
        let (pose, _, v, w) = Self::frame(k, b);
        v + cross_y(w, p - pose.position)
    }

    /// Force `f` on body `b` (none: the floor) at the frame point `at`.
    #[inline]
    fn apply(loads: &mut Loads, b: Option<usize>, k: &Kinematics, at: Vec2, f: Vec2) {
        if let Some(i) = b {
            Self::apply_at_arm(loads, b, at - k.pose[i].position, f, 0.0);
        }
    }

    /// Force `f` on body `b` (none: the floor) at `arm` from its centre of
    /// mass, and the pitch moment `m`, added to its loads in one update.
    #[inline]
    fn apply_at_arm(loads: &mut Loads, b: Option<usize>, arm: Vec2, f: Vec2, m: f64) {
        if let Some(i) = b {
            loads.force[i] += f;
            loads.moment[i] += moment_y(arm, f) + m;
        }
    }

    fn bushing_loads(&self, k: &Kinematics, loads: &mut Loads) {
        for (j, bu) in self.bushings.iter().enumerate() {
            let (parent, parent_rotation, parent_v, parent_w) = Self::frame(k, bu.parent);
            let child = k.pose[bu.child];
            // Arms from the centres of mass to the joint, shared by the joint's
            // position, its velocity and the moments of its force.
            let parent_arm = parent_rotation.apply(bu.parent_point);
            let child_arm = k.rotation[bu.child].apply(bu.child_point);
            let (pa, pc) = (parent.position + parent_arm, child.position + child_arm);
            let axes = bu.axes.then(parent_rotation);
            let gap = axes.inverse_apply(pc - pa);
            let gap_rate = axes.inverse_apply(k.velocity[bu.child] + cross_y(k.rate[bu.child], child_arm) - (parent_v + cross_y(parent_w, parent_arm)));
            let bend = child.angle - parent.angle - bu.neutral_angle;
            let bend_rate = k.rate[bu.child] - parent_w;
            let [kx, kz, kr] = bu.stiffness;
            let [cx, cz, cr] = bu.damping;
            let carried = [kx * gap.x + cx * gap_rate.x, kz * gap.y + cz * gap_rate.y, kr * bend + cr * bend_rate];
            loads.bushing[j] = carried;
            let f = axes.apply(Vec2::new(carried[0], carried[1]));
            Self::apply_at_arm(loads, Some(bu.child), child_arm, -f, -carried[2]);
            Self::apply_at_arm(loads, bu.parent, parent_arm, f, carried[2]);
        }
    }

    /// Penetration `d`, position along the surface `s`, point and surface axes.
    #[inline]
    fn contact_geometry(&self, k: &Kinematics, c: &ContactPoint) -> (f64, f64, Vec2, Vec2, Vec2) {
        let [origin, t, n] = k.surface[c.surface];
        let p = k.point(c.body, c.point);
        let rel = p - origin;
        (-rel.dot(&n), rel.dot(&t), p, t, n)
    }

    /// Penetration of every contact point (negative when apart).
    pub fn penetrations(&self, y: &[f64]) -> Vec<f64> {
        let k = self.kinematics(y);
        self.contacts.iter().map(|c| self.contact_geometry(&k, c).0).collect()
    }

    fn contact_loads(&self, k: &Kinematics, hysteresis: Hysteresis, loads: &mut Loads) {
        for (i, c) in self.contacts.iter().enumerate() {
            let (d, s, p, t, n) = self.contact_geometry(k, c);
            let surface = &self.surfaces[c.surface];
            if d <= 0.0 || s < 0.0 || s > surface.length_m {
                continue;
            }
            let v = Self::point_velocity(k, Some(c.body), p) - Self::point_velocity(k, surface.body, p);
            let d_rate = -v.dot(&n);
            let memory = hysteresis.memory();
            let d_max = match hysteresis {
                Hysteresis::Settling(_) => 0.0,
                Hysteresis::Active(m) => m.d_max[i],
            };
            // The wings carry their width share of the strip, the centre part the rest.
            let (mut centre, mut wings, mut wing_pressure) = (0.0, 0.0, 0.0);
            let turning = &mut loads.turning[self.first_zone_slot[i]..][..surface.zones.len()];
            for (z, turning) in surface.zones.iter().zip(turning).filter(|(z, _)| s >= z.from_m && s <= z.to_m) {
                let p = z.laws[c.tissue].pressure_at(d, d_max, turning) + z.damping_n_s_per_m3[c.tissue] * d_rate;
                if z.width_fraction < 1.0 {
                    wings += z.width_fraction;
                    wing_pressure += z.width_fraction * p;
                } else {
                    centre += p;
                }
            }
            let pressure = (1.0 - wings) * centre + wing_pressure;
            let normal = pressure.max(0.0) * c.area_m2;
            let stick = -c.area_m2 * (STICK_STIFFNESS_N_PER_M3 * (s - memory.anchor[i]) + STICK_DAMPING_N_S_PER_M3 * v.dot(&t));
            let limit = surface.friction * normal;
            loads.contact[i] = [d, s, normal, stick];
            let f = normal * n + stick.clamp(-limit, limit) * t;
            Self::apply(loads, Some(c.body), k, p, f);
            Self::apply(loads, surface.body, k, p, -f);
            loads.surface_force[c.surface] -= f;
            if surface.body.is_none() {
                loads.floor_contact_moment += moment_y(p, f);
            }
        }
    }

    /// The soft tissue's share of contact point `i`'s penetration rate: its
    /// compliance over the compliance of tissue and seat in series (1 on a rigid seat).
    fn tissue_share_in(&self, k: &Kinematics, i: usize, d_max: &[f64]) -> f64 {
        let c = &self.contacts[i];
        let (d, s, ..) = self.contact_geometry(k, c);
        let surface = &self.surfaces[c.surface];
        let Some(zone) = surface.zones.iter().find(|z| z.width_fraction == 1.0 && s >= z.from_m && s <= z.to_m) else { return 1.0 };
        if d <= 0.0 {
            return 1.0;
        }
        let (law, tissue, h) = (&zone.laws[c.tissue], &self.tissues[c.tissue].law.loading, 1e-7);
        let before = if d >= d_max[i] { d - h } else { d_max[i] };
        let pressure = law.pressure(d, d_max[i]);
        let combined = (pressure - law.pressure(d - h, before)) / h;
        let own = tissue.slope_at_ordinate(pressure);
        (combined / own).clamp(0.0, 1.0)
    }

    pub fn new_loads(&self) -> Loads {
        Loads {
            bushing: vec![[0.0; 3]; self.bushings.len()],
            force: vec![Vec2::zeros(); self.bodies.len()],
            moment: vec![0.0; self.bodies.len()],
            surface_force: vec![Vec2::zeros(); self.surfaces.len()],
            floor_contact_moment: 0.0,
            contact: vec![[0.0; 4]; self.contacts.len()],
            turning: vec![TurningPoint::default(); self.contacts.iter().map(|c| self.surfaces[c.surface].zones.len()).sum()],
            kinematics: Kinematics::default(),
        }
    }

    /// Memory of a contact that starts at state `y`: on the loading curve, no friction preload.
    pub fn fresh_memory(&self, y: &[f64]) -> ContactMemory {
        let k = self.kinematics(y);
        let (d_max, anchor) = self.contacts.iter().map(|c| {
            let (d, s, ..) = self.contact_geometry(&k, c);
            (d.max(0.0), s)
        }).unzip();
        ContactMemory { d_max, anchor }
    }

    /// After an accepted step whose end-state loads are `loads`: deepen the
    /// hysteresis memory, and let friction springs beyond μN slide.
    pub fn remember(&self, loads: &Loads, memory: &mut ContactMemory) {
        for (i, c) in self.contacts.iter().enumerate() {
            let [d, s, normal, stick] = loads.contact[i];
            if d <= 0.0 || normal <= 0.0 {
                memory.d_max[i] = 0.0;
                memory.anchor[i] = s;
                continue;
            }
            memory.d_max[i] = memory.d_max[i].max(d);
            let limit = self.surfaces[c.surface].friction * normal;
            if stick.abs() > limit {
                // Slide the anchor so that the spring carries exactly μN.
                let excess = (stick.abs() - limit) * stick.signum();
                memory.anchor[i] -= excess / (c.area_m2 * STICK_STIFFNESS_N_PER_M3);
            }
        }
    }

    /// `dy/dt` at state `y`; `loads` receives the loads found on the way.
    pub fn derivative(&self, y: &[f64], input: &FloorInput, hysteresis: Hysteresis, dy: &mut [f64], loads: &mut Loads) {
        let mut k = std::mem::take(&mut loads.kinematics);
        self.kinematics_into(y, &mut k);
        loads.force.iter_mut().for_each(|f| *f = Vec2::zeros());
        loads.moment.iter_mut().for_each(|m| *m = 0.0);
        loads.surface_force.iter_mut().for_each(|f| *f = Vec2::zeros());
        loads.floor_contact_moment = 0.0;
        loads.contact.iter_mut().for_each(|c| *c = [0.0; 4]);
        self.bushing_loads(&k, loads);
        self.contact_loads(&k, hysteresis, loads);
        let nv = self.n_dof();
        let (pitch, pitch_rate) = (y[2 * nv], y[2 * nv + 1]);
        let gravity = rotate(-pitch, Vec2::new(0.0, -self.gravity_m_per_s2));
        for b in 0..self.bodies.len() {
            let Some(i) = self.dof[b] else { continue };
            let frame_acc = self.frame_acceleration(input, pitch_rate, k.pose[b].position, k.velocity[b]);
            let acc = loads.force[b] * self.inverse_mass[b] + gravity - frame_acc;
            dy[i..i + 3].copy_from_slice(&y[nv + i..nv + i + 3]);
            dy[nv + i..nv + i + 3].copy_from_slice(&[acc.x, acc.y, loads.moment[b] * self.inverse_inertia[b] - input.pitch_acc]);
        }
        dy[2 * nv] = pitch_rate;
        dy[2 * nv + 1] = input.pitch_acc;
        loads.kinematics = k;
    }

    /// Acceleration, in floor axes, of a point fixed to the floor at `r` plus the
    /// Coriolis term of a relative velocity `v`.
    pub fn frame_acceleration(&self, input: &FloorInput, pitch_rate: f64, r: Vec2, v: Vec2) -> Vec2 {
        input.acc + cross_y(input.pitch_acc, r) - pitch_rate * pitch_rate * r + 2.0 * cross_y(pitch_rate, v)
    }

    /// Absolute acceleration (floor axes) of the body-local point `local` of body
    /// `b`, from the kinematics and derivative of a state and the floor's pitch rate.
    pub fn point_acceleration_in(&self, k: &Kinematics, pitch_rate: f64, dy: &[f64], input: &FloorInput, b: usize, local: Vec2) -> Vec2 {
        let nv = self.n_dof();
        let rho = k.rotation[b].apply(local);
        let p = k.pose[b].position + rho;
        let (rel_acc, rel_vel) = match self.dof[b] {
            Some(i) => {
                let (w, alpha) = (k.rate[b], dy[nv + i + 2]);
                (Vec2::new(dy[nv + i], dy[nv + i + 1]) + cross_y(alpha, rho) - w * w * rho, k.velocity[b] + cross_y(w, rho))
            }
            None => (Vec2::zeros(), Vec2::zeros()),
        };
        rel_acc + self.frame_acceleration(input, pitch_rate, p, rel_vel)
    }

    /// Vertical acceleration of the interface between contact point `i`'s tissue
    /// and the seat (where a sit-bar sits, thesis 3.2).
    pub fn interface_acceleration_z(&self, k: &Kinematics, pitch_rate: f64, dy: &[f64], input: &FloorInput, i: usize, d_max: &[f64]) -> f64 {
        let c = &self.contacts[i];
        let surface = &self.surfaces[c.surface];
        let skin_at = k.point(c.body, c.point);
        let skin = self.point_acceleration_in(k, pitch_rate, dy, input, c.body, c.point);
        let on_seat = match surface.body {
            Some(b) => self.point_acceleration_in(k, pitch_rate, dy, input, b, k.pose[b].local(skin_at)),
            None => self.frame_acceleration(input, pitch_rate, skin_at, Vec2::zeros()),
        };
        let n = k.surface[c.surface][2];
        let share = self.tissue_share_in(k, i, d_max);
        // Along the surface the sit-bar is held by friction; along its normal the
        // foam's share of the deflection rate carries it with the body.
        (on_seat + (1.0 - share) * (skin - on_seat).dot(&n) * n).y
    }

    /// Position along surface `i` and penetration into it (negative when
    /// apart) of the frame point `p` at state `y`.
    pub fn on_surface(&self, y: &[f64], i: usize, p: Vec2) -> (f64, f64) {
        let surface = &self.surfaces[i];
        let rel = surface.body.map_or(p, |b| self.pose(y, b).local(p)) - surface.origin;
        (rel.dot(&surface.tangent), -rel.dot(&surface.normal))
    }

    /// Frame-axes pose of body `b` at state `y`.
    pub fn pose(&self, y: &[f64], b: usize) -> Pose {
        match self.dof[b] {
            Some(i) => Pose { position: Vec2::new(y[i], y[i + 1]), angle: y[i + 2] },
            None => self.bodies[b].pose0,
        }
    }

    /// Angle of bushing `j`'s child relative to its parent at state `y`.
    pub fn bend(&self, y: &[f64], j: usize) -> f64 {
        let b = &self.bushings[j];
        self.pose(y, b.child).angle - b.parent.map_or(0.0, |p| self.pose(y, p).angle)
    }

    /// Force and moment (about the floor origin) that the floor exerts on the
    /// bodies attached to it: fixed bodies and bushings to the floor.
    pub fn floor_reaction(&self, y: &[f64], dy: &[f64], input: &FloorInput, loads: &Loads) -> (Vec2, f64) {
        let k = self.kinematics(y);
        let (pitch, pitch_rate) = (y[2 * self.n_dof()], y[2 * self.n_dof() + 1]);
        let gravity = rotate(-pitch, Vec2::new(0.0, -self.gravity_m_per_s2));
        let mut force = Vec2::zeros();
        let mut moment = 0.0;
        for (b, body) in self.bodies.iter().enumerate().filter(|(_, b)| b.fixed) {
            let acc = self.point_acceleration_in(&k, pitch_rate, dy, input, b, Vec2::zeros());
            let f = body.mass_kg * (acc - gravity) - loads.force[b];
            force += f;
            moment += moment_y(k.pose[b].position, f) + body.inertia_kg_m2 * input.pitch_acc - loads.moment[b];
        }
        for (j, bu) in self.bushings.iter().enumerate().filter(|(_, bu)| bu.parent.is_none()) {
            let [fx, fz, m] = loads.bushing[j];
            let on_child = -rotate(bu.axis_angle, Vec2::new(fx, fz));
            force += on_child;
            moment += moment_y(bu.parent_point, on_child) - m;
        }
        (force, moment)
    }
}

/// Static equilibrium: largest residual force accepted (N), Newton iterations, retries.
const STATIC_TOLERANCE_N: f64 = 1e-6;
/// Residual accepted when Newton stalls: 1e-4 of a 75 kg occupant's weight.
pub const STALLED_ACCEPTABLE_N: f64 = 0.07;
const NEWTON_ITERATIONS: usize = 40;
const SETTLING_RETRIES: usize = 5;
/// Settling: velocities are bled off at this rate (1/s) until the occupant rests.
const RELAXATION_RATE_PER_S: f64 = 20.0;
/// Settling's time step, below the stable step of the reference occupants so
/// that the contacts' loading curves, stiffer than the joints, stay stable too.
const SETTLING_STEP_S: f64 = 2.5e-4;
/// Classical RK4 is stable to `|λ h| ≈ 2.6–2.8`; the margin covers what the
/// per-bushing estimate leaves out (lever arms, contact): the reference
/// occupant's linearization at rest (`vibration::linear`) leaves RK4 stable
/// up to 2.11/ω (0.81 ms) on both seats, and settling runs at 1.9/ω at most, 10 % below.
const RK4_STABLE: f64 = 1.9;

impl System {
    /// The largest step RK4 stays stable with: `|λ h|` within its stability
    /// region for the fastest bushing mode, whose eigenvalue has modulus `ω` when
    /// underdamped and `σ + √(σ² − ω²)` when overdamped (a chain of equal joints
    /// doubles stiffness and damping for its highest mode).
    pub fn stable_rk4_step(&self) -> f64 {
        let fastest = self
            .bushings
            .iter()
            .flat_map(|b| {
                let inv_mass = 1.0 / self.bodies[b.child].mass_kg + b.parent.map_or(0.0, |p| 1.0 / self.bodies[p].mass_kg);
                let inv_inertia = 1.0 / self.bodies[b.child].inertia_kg_m2 + b.parent.map_or(0.0, |p| 1.0 / self.bodies[p].inertia_kg_m2);
                (0..3).map(move |i| {
                    let inv = if i < 2 { inv_mass } else { inv_inertia };
                    let (omega, sigma) = ((2.0 * b.stiffness[i] * inv).sqrt(), b.damping[i] * inv);
                    if sigma > omega {
                        sigma + (sigma * sigma - omega * omega).sqrt()
                    } else {
                        omega
                    }
                })
            })
            .fold(0.0, f64::max);
        RK4_STABLE / fastest
    }

    /// The static equilibrium under gravity nearest `y` (thesis §4.2.3: the model
    /// is set above the seat and sinks in): damped settling on the loading curves,
    /// until the occupant is still or `max_settling_s` has passed, then Newton's
    /// method on the static forces. Returns the residual (N or N·m).
    pub fn settle(&self, y: &mut [f64], memory: &mut ContactMemory, max_settling_s: f64) -> Result<f64, String> {
        self.settle_for(y, memory, max_settling_s, true)
    }

    /// `settle`, settling for the whole `settling_s` unless `until_still`.
    fn settle_for(&self, y: &mut [f64], memory: &mut ContactMemory, settling_s: f64, until_still: bool) -> Result<f64, String> {
        let nv = self.n_dof();
        let mut integrator = Rk4::new(self);
        // Heavily damped joints (a user's damping factor) need a shorter step.
        let h = SETTLING_STEP_S.min(self.stable_rk4_step());
        for _ in 0..(settling_s / h).ceil() as usize {
            integrator.settling_step(self, y, h, memory);
            let bleed = (-RELAXATION_RATE_PER_S * h).exp();
            y[nv..2 * nv].iter_mut().for_each(|v| *v *= bleed);
            if until_still && y[nv..2 * nv].iter().all(|v| v.abs() < 1e-3) {
                break;
            }
        }
        y[nv..].iter_mut().for_each(|v| *v = 0.0);
        let residual = self.newton_equilibrium(y, memory, &mut integrator.loads)?;
        memory.d_max = self.penetrations(y).into_iter().map(|d| d.max(0.0)).collect();
        Ok(residual)
    }

    /// `settle`, and when Newton's method stalls at a kink of the contact laws,
    /// settle a little more from where it stopped and try again. A retry starts
    /// at rest (Newton leaves no velocity), so it settles for its whole time:
    /// stopping once still would stop at once. The state of the smallest
    /// residual is kept, also when a later retry goes astray.
    pub fn settle_robustly(&self, y: &mut [f64], memory: &mut ContactMemory, max_settling_s: f64) -> Result<f64, String> {
        let residual = self.settle(y, memory, max_settling_s)?;
        if residual < STATIC_TOLERANCE_N {
            return Ok(residual);
        }
        let mut best = (residual, y.to_vec(), memory.clone());
        for retry in 0..SETTLING_RETRIES {
            if best.0 < STATIC_TOLERANCE_N {
                break;
            }
            match self.settle_for(y, memory, 0.5 * 2f64.powi(retry as i32), false) {
                Ok(residual) if residual < best.0 => best = (residual, y.to_vec(), memory.clone()),
                Ok(_) => {}
                Err(_) => break,
            }
        }
        let (residual, best_y, best_memory) = best;
        y.copy_from_slice(&best_y);
        *memory = best_memory;
        // Newton can stall on a kink of the piecewise-linear contact laws a few
        // millinewtons from equilibrium; that is at rest for any practical purpose.
        if residual < STALLED_ACCEPTABLE_N {
            Ok(residual)
        } else {
            Err(self.not_converged(y, memory))
        }
    }

    /// Where the static residual at `y` is largest, for the error message.
    fn not_converged(&self, y: &[f64], memory: &ContactMemory) -> String {
        let r = self.static_residual(y, memory, &mut self.new_loads(), &mut vec![0.0; self.n_state()]);
        let k = (0..r.len()).max_by(|a, b| r[*a].abs().total_cmp(&r[*b].abs())).unwrap_or(0);
        let (name, component) = self.dof.iter().zip(&self.bodies).find_map(|(dof, b)| dof.filter(|i| (*i..*i + 3).contains(&k)).map(|i| (b.name.as_str(), k - i))).unwrap_or(("?", 0));
        let (what, unit) = [("fore-aft force", "N"), ("vertical force", "N"), ("pitch moment", "N·m")][component];
        format!("the static equilibrium did not converge: largest residual {:.3e} {unit}, the {what} on the {name}", r.get(k).map_or(f64::NAN, |x| x.abs()))
    }

    /// Generalized static forces `m a` at positions `q`, at rest, level floor.
    fn static_residual(&self, y: &[f64], memory: &ContactMemory, loads: &mut Loads, dy: &mut [f64]) -> Vec<f64> {
        self.derivative(y, &FloorInput::default(), Hysteresis::Settling(memory), dy, loads);
        let nv = self.n_dof();
        let mut r = vec![0.0; nv];
        for (b, body) in self.bodies.iter().enumerate() {
            if let Some(i) = self.dof[b] {
                r[i] = body.mass_kg * dy[nv + i];
                r[i + 1] = body.mass_kg * dy[nv + i + 1];
                r[i + 2] = body.inertia_kg_m2 * dy[nv + i + 2];
            }
        }
        r
    }

    fn newton_equilibrium(&self, y: &mut [f64], memory: &ContactMemory, loads: &mut Loads) -> Result<f64, String> {
        let nv = self.n_dof();
        let mut dy = vec![0.0; self.n_state()];
        let norm = |r: &[f64]| r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        // The line search minimizes the squared residual, a smoother measure
        // than the largest component across the kinks of the contact laws.
        let merit = |r: &[f64]| r.iter().map(|x| x * x).sum::<f64>();
        let mut r = self.static_residual(y, memory, loads, &mut dy);
        for _ in 0..NEWTON_ITERATIONS {
            // f64::max skips NaN, so a blown-up settling would look converged.
            if let Some(i) = r.iter().chain(y.iter()).position(|v| !v.is_finite()) {
                return Err(format!("settling became non-finite (component {i}); the occupant or seat is unstable at these parameters"));
            }
            if norm(&r) < STATIC_TOLERANCE_N {
                return Ok(norm(&r));
            }
            let mut jacobian = nalgebra::DMatrix::<f64>::zeros(nv, nv);
            for j in 0..nv {
                let (saved, dq) = (y[j], 1e-7);
                y[j] = saved + dq;
                let rp = self.static_residual(y, memory, loads, &mut dy);
                y[j] = saved;
                for i in 0..nv {
                    jacobian[(i, j)] = (rp[i] - r[i]) / dq;
                }
            }
            let rhs = -nalgebra::DVector::from_column_slice(&r);
            let step = jacobian.lu().solve(&rhs).ok_or("the static equilibrium has a singular stiffness (a body is unsupported)")?;
            let start: Vec<f64> = y[..nv].to_vec();
            let mut fraction = 1.0;
            loop {
                for i in 0..nv {
                    y[i] = start[i] + fraction * step[i];
                }
                let trial = self.static_residual(y, memory, loads, &mut dy);
                if merit(&trial) < merit(&r) || fraction < 1e-4 {
                    r = trial;
                    break;
                }
                fraction *= 0.5;
            }
        }
        Ok(norm(&r))
    }
}

/// Classical Runge–Kutta on a `System` while it settles, with buffers kept between steps.
#[derive(Clone, Debug)]
pub struct Rk4 {
    k: [Vec<f64>; 4],
    stage: Vec<f64>,
    pub loads: Loads,
}

impl Rk4 {
    pub fn new(system: &System) -> Rk4 {
        let n = system.n_state();
        Rk4 { k: [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]], stage: vec![0.0; n], loads: system.new_loads() }
    }

    /// Advance `y` by `h` on a resting floor, on the contacts' loading curves;
    /// the first stage also updates the contact memory.
    pub fn settling_step(&mut self, system: &System, y: &mut [f64], h: f64, memory: &mut ContactMemory) {
        let [k1, k2, k3, k4] = &mut self.k;
        let floor = FloorInput::default();
        system.derivative(y, &floor, Hysteresis::Settling(memory), k1, &mut self.loads);
        system.remember(&self.loads, memory);
        let hysteresis = Hysteresis::Settling(memory);
        for (s, (yi, ki)) in self.stage.iter_mut().zip(y.iter().zip(k1.iter())) {
            *s = yi + 0.5 * h * ki;
        }
        system.derivative(&self.stage, &floor, hysteresis, k2, &mut self.loads);
        for (s, (yi, ki)) in self.stage.iter_mut().zip(y.iter().zip(k2.iter())) {
            *s = yi + 0.5 * h * ki;
        }
        system.derivative(&self.stage, &floor, hysteresis, k3, &mut self.loads);
        for (s, (yi, ki)) in self.stage.iter_mut().zip(y.iter().zip(k3.iter())) {
            *s = yi + h * ki;
        }
        system.derivative(&self.stage, &floor, hysteresis, k4, &mut self.loads);
        for (i, yi) in y.iter_mut().enumerate() {
            *yi += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
}
