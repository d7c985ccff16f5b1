//! Gmsh MSH 4.1 ASCII importer.
//!
//! Reads `$PhysicalNames`, `$Entities`, `$Nodes` and `$Elements`; other
//! sections are skipped. Tetrahedra (type 4, TET4; type 11, TET10) become
//! elements, all of one type. Physical volumes become regions (ascending
//! physical tag; tetrahedra of untagged volumes go to a region `"unnamed"`).
//! Every physical group of dimension 0–2 becomes a node set of its
//! elements' nodes; physical surfaces also become face sets, each triangle
//! (type 2 or 9) matched to a tetrahedron face by its corners.

use super::{ElementKind, Face, Mesh, TET_FACES};
use nalgebra::Vector3;
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fmt;

/// Why an MSH file could not be read.
#[derive(Clone, Debug, PartialEq)]
pub struct MshError(pub String);

impl fmt::Display for MshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "MSH 4.1 import: {}", self.0)
    }
}

impl std::error::Error for MshError {}

fn err<T>(message: impl Into<String>) -> Result<T, MshError> {
    Err(MshError(message.into()))
}

/// Gmsh TET10 node order differs from C3D10 in the last two mid-edge nodes
/// (Gmsh: 8 on edge 2–3, 9 on edge 1–3).
const GMSH_TET10_TO_C3D10: [usize; 10] = [0, 1, 2, 3, 4, 5, 6, 7, 9, 8];

/// Whitespace-separated tokens of one section, parsed on demand.
struct Tokens<'a> {
    section: &'static str,
    iter: std::str::SplitWhitespace<'a>,
}

impl Tokens<'_> {
    fn next<T: std::str::FromStr>(&mut self) -> Result<T, MshError> {
        let token = self.iter.next();
        match token.map(str::parse) {
            Some(Ok(v)) => Ok(v),
            _ => err(format!(
                "bad or missing number {token:?} in ${}",
                self.section
            )),
        }
    }

    fn skip(&mut self, count: usize) -> Result<(), MshError> {
        for _ in 0..count {
            self.next::<f64>()?;
        }
        Ok(())
    }
}

/// Body of section `$name … $Endname`, if present.
fn section<'a>(text: &'a str, name: &str) -> Result<Option<&'a str>, MshError> {
    let Some(start) = text.find(&format!("${name}\n")) else {
        return Ok(None);
    };
    let body = &text[start + name.len() + 2..];
    match body.find(&format!("$End{name}")) {
        Some(end) => Ok(Some(&body[..end])),
        None => err(format!("${name} without $End{name}")),
    }
}

fn tokens<'a>(text: &'a str, name: &'static str) -> Result<Tokens<'a>, MshError> {
    match section(text, name)? {
        Some(body) => Ok(Tokens {
            section: name,
            iter: body.split_whitespace(),
        }),
        None => err(format!("missing ${name} section")),
    }
}

/// Parses an MSH 4.1 ASCII file.
pub fn read_msh(text: &str) -> Result<Mesh, MshError> {
    let text = text.replace("\r\n", "\n");
    let mut format = tokens(&text, "MeshFormat")?;
    let (version, binary): (String, u8) = (format.next()?, format.next()?);
    if !version.starts_with("4.1") || binary != 0 {
        return err(format!(
            "only ASCII version 4.1 is supported, got {version} (binary {binary})"
        ));
    }
    let names = physical_names(&text)?;
    let entity_tags = entities(&text)?;
    let (nodes, node_index) = nodes(&text)?;
    let blocks = element_blocks(&text, &node_index)?;
    build_mesh(nodes, &blocks, &entity_tags, &names)
}

/// `(dim, physical tag) → name`.
fn physical_names(text: &str) -> Result<BTreeMap<(usize, i64), String>, MshError> {
    let mut names = BTreeMap::new();
    let Some(body) = section(text, "PhysicalNames")? else {
        return Ok(names);
    };
    for line in body.lines().skip(1).filter(|l| !l.trim().is_empty()) {
        let (head, name) = line
            .split_once('"')
            .ok_or(MshError(format!("bad physical name line {line:?}")))?;
        let mut t = Tokens {
            section: "PhysicalNames",
            iter: head.split_whitespace(),
        };
        let (dim, tag) = (t.next()?, t.next()?);
        names.insert((dim, tag), name.trim_end().trim_end_matches('"').to_owned());
    }
    Ok(names)
}

/// `(dim, entity tag) → physical tags`.
fn entities(text: &str) -> Result<HashMap<(usize, i64), Vec<i64>>, MshError> {
    let mut map = HashMap::new();
    let Some(_) = section(text, "Entities")? else {
        return Ok(map);
    };
    let mut t = tokens(text, "Entities")?;
    let counts: [usize; 4] = [t.next()?, t.next()?, t.next()?, t.next()?];
    for (dim, &count) in counts.iter().enumerate() {
        for _ in 0..count {
            let tag: i64 = t.next()?;
            t.skip(if dim == 0 { 3 } else { 6 })?; // point coordinates or bounding box
            let n_physical: usize = t.next()?;
            let physical = (0..n_physical)
                .map(|_| t.next())
                .collect::<Result<Vec<i64>, _>>()?;
            if dim > 0 {
                let n_bounding: usize = t.next()?;
                t.skip(n_bounding)?;
            }
            map.insert((dim, tag), physical);
        }
    }
    Ok(map)
}

/// Node coordinates in file order and `node tag → index`.
type NodeTable = (Vec<Vector3<f64>>, HashMap<usize, usize>);

/// Reads `$Nodes`.
fn nodes(text: &str) -> Result<NodeTable, MshError> {
    let mut t = tokens(text, "Nodes")?;
    let (blocks, total): (usize, usize) = (t.next()?, t.next()?);
    t.skip(2)?; // min and max node tag
    let mut coords = Vec::with_capacity(total);
    let mut index = HashMap::with_capacity(total);
    for _ in 0..blocks {
        let (_dim, _entity): (usize, i64) = (t.next()?, t.next()?);
        let (parametric, count): (u8, usize) = (t.next()?, t.next()?);
        if parametric != 0 {
            return err("parametric nodes are not supported");
        }
        let tags = (0..count)
            .map(|_| t.next())
            .collect::<Result<Vec<usize>, _>>()?;
        for tag in tags {
            let x = Vector3::new(t.next()?, t.next()?, t.next()?);
            if index.insert(tag, coords.len()).is_some() {
                return err(format!("node tag {tag} defined twice"));
            }
            coords.push(x);
        }
    }
    Ok((coords, index))
}

/// One `$Elements` block with node tags already converted to indices.
struct ElementBlock {
    dim: usize,
    entity: i64,
    element_type: u32,
    connectivity: Vec<Vec<usize>>,
}

fn nodes_of_type(element_type: u32) -> Result<usize, MshError> {
    Ok(match element_type {
        15 => 1,  // point
        1 => 2,   // line
        8 => 3,   // 3-node line
        2 => 3,   // triangle
        9 => 6,   // 6-node triangle
        4 => 4,   // tetrahedron
        11 => 10, // 10-node tetrahedron
        other => return err(format!("unsupported element type {other}")),
    })
}

fn element_blocks(
    text: &str,
    node_index: &HashMap<usize, usize>,
) -> Result<Vec<ElementBlock>, MshError> {
    let mut t = tokens(text, "Elements")?;
    let blocks: usize = t.next()?;
    t.skip(3)?; // total count, min and max element tag
    let mut out = Vec::with_capacity(blocks);
    for _ in 0..blocks {
        let (dim, entity, element_type, count): (usize, i64, u32, usize) =
            (t.next()?, t.next()?, t.next()?, t.next()?);
        let per = nodes_of_type(element_type)?;
        let mut connectivity = Vec::with_capacity(count);
        for _ in 0..count {
            let _tag: usize = t.next()?;
            let conn = (0..per)
                .map(|_| {
                    let tag: usize = t.next()?;
                    node_index
                        .get(&tag)
                        .copied()
                        .ok_or(MshError(format!("unknown node tag {tag}")))
                })
                .collect::<Result<Vec<_>, _>>()?;
            connectivity.push(conn);
        }
        out.push(ElementBlock {
            dim,
            entity,
            element_type,
            connectivity,
        });
    }
    Ok(out)
}

fn group_name(names: &BTreeMap<(usize, i64), String>, dim: usize, tag: i64) -> String {
    names
        .get(&(dim, tag))
        .cloned()
        .unwrap_or_else(|| format!("physical{dim}_{tag}"))
}

fn build_mesh(
    nodes: Vec<Vector3<f64>>,
    blocks: &[ElementBlock],
    entity_tags: &HashMap<(usize, i64), Vec<i64>>,
    names: &BTreeMap<(usize, i64), String>,
) -> Result<Mesh, MshError> {
    let physical = |b: &ElementBlock| {
        entity_tags
            .get(&(b.dim, b.entity))
            .cloned()
            .unwrap_or_default()
    };
    let tets: Vec<&ElementBlock> = blocks.iter().filter(|b| b.dim == 3).collect();
    let kind = match tets
        .iter()
        .map(|b| b.element_type)
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect::<Vec<_>>()[..]
    {
        [4] => ElementKind::Tet4,
        [11] => ElementKind::Tet10,
        [] => return err("no tetrahedra"),
        _ => return err("mixed or non-tetrahedral volume elements"),
    };
    // Regions: physical volume tags in ascending order, then "unnamed".
    let volume_tags: BTreeSet<i64> = tets
        .iter()
        .filter_map(|b| physical(b).first().copied())
        .collect();
    let mut region_names: Vec<String> = volume_tags
        .iter()
        .map(|&t| group_name(names, 3, t))
        .collect();
    let unnamed = region_names.len();
    let mut connectivity = Vec::new();
    let mut regions = Vec::new();
    for b in &tets {
        let region = match physical(b).first() {
            Some(tag) => volume_tags
                .iter()
                .position(|t| t == tag)
                .expect("collected above"),
            None => unnamed,
        };
        for conn in &b.connectivity {
            match kind {
                ElementKind::Tet4 => connectivity.extend_from_slice(conn),
                ElementKind::Tet10 => {
                    connectivity.extend(GMSH_TET10_TO_C3D10.iter().map(|&k| conn[k]))
                }
            }
            regions.push(region);
        }
    }
    if regions.contains(&unnamed) {
        region_names.push("unnamed".to_owned());
    }
    let mut mesh = Mesh::new(kind, nodes, connectivity, "");
    mesh.regions = regions;
    mesh.region_names = region_names;
    if let Some(e) = (0..mesh.element_count()).find(|&e| mesh.corner_volume(e) <= 0.0) {
        return err(format!(
            "tetrahedron {e} has non-positive volume (node order)"
        ));
    }
    let faces = face_lookup(&mesh);
    for b in blocks.iter().filter(|b| b.dim < 3) {
        for tag in physical(b) {
            let name = group_name(names, b.dim, tag);
            let set = mesh.node_sets.entry(name.clone()).or_default();
            set.extend(b.connectivity.iter().flatten());
            if b.dim == 2 && matches!(b.element_type, 2 | 9) {
                let face_set = mesh.face_sets.entry(name).or_default();
                for tri in &b.connectivity {
                    let key = sorted_corners([tri[0], tri[1], tri[2]]);
                    match faces.get(&key) {
                        Some(&face) => face_set.push(face),
                        None => {
                            return err(format!(
                                "triangle {tri:?} of surface {tag} is no tetrahedron face"
                            ))
                        }
                    }
                }
            }
        }
    }
    for set in mesh.node_sets.values_mut() {
        set.sort_unstable();
        set.dedup();
    }
    Ok(mesh)
}

fn sorted_corners(mut c: [usize; 3]) -> [usize; 3] {
    c.sort_unstable();
    c
}

/// Sorted face corners → face (the first element, for interior faces).
fn face_lookup(mesh: &Mesh) -> HashMap<[usize; 3], Face> {
    let mut map = HashMap::new();
    for element in 0..mesh.element_count() {
        let conn = mesh.element(element);
        for (local, c) in TET_FACES.iter().enumerate() {
            map.entry(sorted_corners(c.map(|k| conn[k])))
                .or_insert(Face { element, local });
        }
    }
    map
}
