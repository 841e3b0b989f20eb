//! HydroDyn's Morison members as `[[platform.members]]`: joints, circular property sets, the
//! simple, depth-based or member-based coefficients, the joints' axial coefficients and PropPot.
//! vfmoor's member has one coefficient of each kind: where HydroDyn's vary along a member (its
//! two ends, the depth table) or between its two joints, the mean is taken, and noted.

use super::entries::{array, Entries, Note};
use super::lex::{Source, Val};
use super::table::Table;
use crate::Error;
use nalgebra::Vector3;
use std::collections::BTreeMap;
use toml::Value;

const KEY: &str = "platform.members";

/// A member's coefficients: Cd, Ca, Cp, AxCd, AxCa, AxCp.
type Coefs = [f64; 6];

/// Reads the coefficients `names` (Cd, Ca, Cp, AxCd, AxCa, AxCp in the table's spelling) of row
/// `r`; a column the version lacks (SimplAxCd before OpenFAST 3) is 0.
fn coefs(t: &Table, r: usize, names: [&str; 6]) -> Result<Coefs, Error> {
    let mut c = [0.0; 6];
    for (k, n) in names.iter().enumerate() {
        if t.has(n) {
            c[k] = t.num(r, n)?;
        }
    }
    Ok(c)
}

/// The tables of a HydroDyn file that members refer to.
struct Tables<'a> {
    joints: Table<'a>,
    props: Table<'a>,
    axial: Option<Table<'a>>,
    simple: Option<Table<'a>>,
    depth: Option<Table<'a>>,
    member: Option<Table<'a>>,
}

/// The table counted by the first of `counts` the file has, its header starting with `first`.
fn counted<'a>(hd: &'a Source, counts: &[&str], first: &str) -> Result<Option<Table<'a>>, Error> {
    match counts.iter().find_map(|n| hd.find(n)) {
        Some(n) => Table::counted(hd, &n, first).map(Some),
        None => Ok(None),
    }
}

impl<'a> Tables<'a> {
    fn read(hd: &'a Source) -> Result<Tables<'a>, Error> {
        if let Some(rect) = hd.find("NPropSetsRec") {
            if rect.count()? > 0 {
                return Err(rect.err("vfmoor's members are circular", "give 0 rectangular property sets"));
            }
        }
        let sets = match hd.find("NPropSetsCyl") {
            Some(v) => v,
            None => hd.get("NPropSets")?,
        };
        Ok(Tables {
            joints: Table::counted(hd, &hd.get("NJoints")?, "JointID")?,
            props: Table::counted(hd, &sets, "PropSetID")?,
            axial: counted(hd, &["NAxCoef"], "AxCoefID")?,
            simple: Table::at_header(hd, "SimplCd", 1, 0).ok(),
            depth: counted(hd, &["NCoefDpthCyl", "NCoefDpth"], "Dpth")?,
            member: counted(hd, &["NCoefMembersCyl", "NCoefMembers"], "MemberID")?,
        })
    }

    /// The coefficients at depth `d` [m] below the still-water level: the depth table
    /// interpolated linearly, held beyond its ends.
    fn at_depth(&self, d: f64) -> Result<Coefs, Error> {
        let Some(t) = &self.depth else { return Ok([0.0; 6]) };
        let names = ["DpthCd", "DpthCa", "DpthCp", "DpthAxCd", "DpthAxCa", "DpthAxCp"];
        let mut rows = vec![];
        for r in 0..t.len() {
            rows.push((t.num(r, "Dpth")?, coefs(t, r, names)?));
        }
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        let Some(first) = rows.first() else { return Ok([0.0; 6]) };
        if d <= first.0 {
            return Ok(first.1);
        }
        for w in rows.windows(2) {
            let ((d0, c0), (d1, c1)) = (w[0], w[1]);
            if d <= d1 {
                let s = (d - d0) / (d1 - d0);
                return Ok(std::array::from_fn(|k| c0[k] + s * (c1[k] - c0[k])));
            }
        }
        Ok(rows[rows.len() - 1].1)
    }
}

/// What the translation of the members leaves out, by member ID: one note each.
#[derive(Default)]
struct Said {
    varied: Vec<i64>,
    joints_differ: Vec<i64>,
    taper: Vec<i64>,
    axial_pressure: Vec<i64>,
    shared_ends: Vec<i64>,
    overlap: Vec<i64>,
}

/// One member, resolved.
struct Member {
    id: i64,
    joints: [i64; 2],
    coefs: Coefs,
    axial: [[f64; 3]; 2],
    tapered: bool,
    pot: bool,
}

/// Every member of the HydroDyn file as `[[platform.members]]`; `reference`: the platform
/// reference point from the still-water level [m].
pub fn put(hd: &Source, reference: Vector3<f64>, e: &mut Entries, notes: &mut Vec<Note>) -> Result<(), Error> {
    let Some(nm) = hd.find("NMembers") else { return Ok(()) };
    if let Some(w) = hd.find("WaveDisp") {
        let kind = if w.int()? == 0 { "undisplaced" } else { "displaced" };
        e.put(
            "platform",
            None,
            "wave_kinematics",
            Value::String(kind.into()),
            format!("{} = {}", w.from(), w.raw()),
        );
    }
    group_notes(hd, notes)?;
    if nm.count()? == 0 {
        return Ok(());
    }
    let t = Tables::read(hd)?;
    let members = Table::counted(hd, &nm, "MemberID")?;
    let mut said = Said::default();
    let mut done = vec![];
    for r in 0..members.len() {
        done.push(member(&members, r, &t, reference, e, &mut said)?);
    }
    let mut uses: BTreeMap<i64, usize> = BTreeMap::new();
    for m in &done {
        for j in m.joints {
            *uses.entry(j).or_default() += 1;
        }
    }
    for m in &done {
        let ends = m.axial.iter().any(|a| a[0] != 0.0 || a[1] != 0.0);
        if ends && m.joints.iter().any(|j| uses[j] > 1) {
            said.shared_ends.push(m.id);
        }
        if !m.pot && (m.axial.iter().any(|a| a[2] != 0.0) || (m.tapered && m.coefs[5] != 0.0)) {
            said.axial_pressure.push(m.id);
        }
    }
    push_notes(&said, &nm, notes);
    Ok(())
}

/// A joint of member row `r` (column `col`): its position from the reference point and row.
fn joint(
    m: &Table,
    r: usize,
    col: &str,
    t: &Tables,
    reference: Vector3<f64>,
) -> Result<(Vector3<f64>, usize, i64), Error> {
    let id = m.int(r, col)?;
    let j = t.joints.row_of("JointID", id)?.ok_or_else(|| {
        m.err(
            r,
            col,
            format!("= {id}: the joints table has no joint {id}"),
            "give the ID of a joint of MEMBER JOINTS",
        )
    })?;
    let x = Vector3::new(
        t.joints.num(j, "Jointxi")?,
        t.joints.num(j, "Jointyi")?,
        t.joints.num(j, "Jointzi")?,
    );
    Ok((x - reference, j, id))
}

/// The diameter of property set column `col` of member row `r` [m].
fn diameter(m: &Table, r: usize, col: &str, t: &Tables) -> Result<(f64, String), Error> {
    let id = m.int(r, col)?;
    let p = t.props.row_of("PropSetID", id)?.ok_or_else(|| {
        m.err(
            r,
            col,
            format!("= {id}: no property set {id}"),
            "give the ID of a row of the cross-section properties",
        )
    })?;
    let d = t.props.num(p, "PropD")?;
    if d <= 0.0 {
        return Err(t.props.err(p, "PropD", format!("= {d} m"), "give a positive diameter"));
    }
    Ok((d, t.props.from(p, &format!("PropD of set {id}"))))
}

/// The axial coefficients (AxCd, AxCa, AxCp) of joint row `j`.
fn joint_axial(j: usize, t: &Tables) -> Result<[f64; 3], Error> {
    let (Some(ax), true) = (&t.axial, t.joints.has("JointAxID")) else {
        return Ok([0.0; 3]);
    };
    let id = t.joints.int(j, "JointAxID")?;
    let a = ax.row_of("AxCoefID", id)?.ok_or_else(|| {
        t.joints.err(
            j,
            "JointAxID",
            format!("= {id}: no axial coefficient set {id}"),
            "give the ID of a row of AXIAL COEFFICIENTS",
        )
    })?;
    Ok([ax.num(a, "AxCd")?, ax.num(a, "AxCa")?, ax.num(a, "AxCp")?])
}

/// The coefficients of member row `r` by its MCoefMod, and where they came from; `varied`: they
/// change along the member (and the mean or the middle's is taken).
fn member_coefs(m: &Table, r: usize, t: &Tables, depths: [f64; 3]) -> Result<(Coefs, String, bool), Error> {
    let model = m.int(r, "MCoefMod")?;
    let missing = |what: &str| {
        m.err(
            r,
            "MCoefMod",
            format!("= {model}, but the file has no {what} table"),
            "give the table, or another MCoefMod",
        )
    };
    match model {
        1 => {
            let s = t.simple.as_ref().ok_or_else(|| missing("simple coefficient"))?;
            let names = ["SimplCd", "SimplCa", "SimplCp", "SimplAxCd", "SimplAxCa", "SimplAxCp"];
            Ok((coefs(s, 0, names)?, s.from(0, "simple coefficients"), false))
        }
        2 => {
            t.depth.as_ref().ok_or_else(|| missing("depth-based coefficient"))?;
            let [a, mid, b] = [t.at_depth(depths[0])?, t.at_depth(depths[1])?, t.at_depth(depths[2])?];
            Ok((
                mid,
                format!(
                    "the depth-based coefficients at the member's middle, {} m deep",
                    depths[1]
                ),
                a != mid || b != mid,
            ))
        }
        3 => {
            let mt = t.member.as_ref().ok_or_else(|| missing("member-based coefficient"))?;
            let id = m.int(r, "MemberID")?;
            let row = mt
                .row_of("MemberID", id)?
                .ok_or_else(|| missing(&format!("member-based row of member {id}")))?;
            let end = |k: &str| {
                let names = ["Cd", "Ca", "Cp", "AxCd", "AxCa", "AxCp"].map(|c| format!("Member{c}{k}"));
                coefs(mt, row, std::array::from_fn(|i| names[i].as_str()))
            };
            let (c1, c2) = (end("1")?, end("2")?);
            let mean = std::array::from_fn(|k| 0.5 * (c1[k] + c2[k]));
            Ok((
                mean,
                mt.from(row, "member-based coefficients, the mean of ends 1 and 2"),
                c1 != c2,
            ))
        }
        n => Err(m.err(
            r,
            "MCoefMod",
            format!("= {n} is no coefficient model"),
            "give 1, 2 or 3",
        )),
    }
}

/// Member row `r` as element `r` of `[[platform.members]]`.
fn member(
    m: &Table,
    r: usize,
    t: &Tables,
    reference: Vector3<f64>,
    e: &mut Entries,
    said: &mut Said,
) -> Result<Member, Error> {
    let id = m.int(r, "MemberID")?;
    if m.has("MSecGeom") && m.int(r, "MSecGeom")? != 1 {
        return Err(m.err(r, "MSecGeom", "vfmoor's members are circular", "give MSecGeom = 1"));
    }
    let (a, ja, ida) = joint(m, r, "MJointID1", t, reference)?;
    let (b, jb, idb) = joint(m, r, "MJointID2", t, reference)?;
    let (da, fa) = diameter(m, r, "MPropSetID1", t)?;
    let (db, fb) = diameter(m, r, "MPropSetID2", t)?;
    let div = m.num(r, "MDivSize")?;
    if div.is_nan() || div <= 0.0 {
        return Err(m.err(r, "MDivSize", format!("= {div} m"), "give a positive element length"));
    }
    let depths = [
        -(a.z + reference.z),
        -(0.5 * (a.z + b.z) + reference.z),
        -(b.z + reference.z),
    ];
    let (c, cfrom, varied) = member_coefs(m, r, t, depths)?;
    let axial = [joint_axial(ja, t)?, joint_axial(jb, t)?];
    let ax = |k: usize| 0.5 * (axial[0][k] + axial[1][k]);
    let pot = m.flag(r, "PropPot")?;
    let i = Some(r);
    let row = m.from(r, &format!("member {id}"));
    let jf = |j: usize, jid: i64| t.joints.from(j, &format!("joint {jid}, less the reference point"));
    e.put(KEY, i, "a", array(a.as_slice()), format!("[m] {}", jf(ja, ida)));
    e.put(KEY, i, "b", array(b.as_slice()), format!("[m] {}", jf(jb, idb)));
    e.put(KEY, i, "diameter", Value::Float(da), format!("[m] {fa}"));
    if db != da {
        e.put(KEY, i, "diameter_b", Value::Float(db), format!("[m] {fb}"));
    }
    e.put(KEY, i, "strip_length", Value::Float(div), format!("[m] {row} MDivSize"));
    for (k, key) in ["cd", "ca", "cp"].iter().enumerate() {
        e.put(KEY, i, key, Value::Float(c[k]), cfrom.clone());
    }
    let axf = format!("the joints' axial coefficients (JointAxID of joints {ida} and {idb}, their mean)");
    e.put(KEY, i, "cd_axial", Value::Float(ax(0)), axf.clone());
    e.put(KEY, i, "ca_axial", Value::Float(ax(1)), axf);
    e.put(KEY, i, "pot", Value::Boolean(pot), format!("{row} PropPot"));
    let tapered = da != db;
    if varied {
        said.varied.push(id);
    }
    if axial[0][..2] != axial[1][..2] {
        said.joints_differ.push(id);
    }
    if tapered && (c[3] != ax(0) || c[4] != ax(1)) {
        said.taper.push(id);
    }
    let overlap = |j: usize| t.joints.has("JointOvrlp") && t.joints.int(j, "JointOvrlp").is_ok_and(|v| v != 0);
    if overlap(ja) || overlap(jb) {
        said.overlap.push(id);
    }
    Ok(Member {
        id,
        joints: [ida, idb],
        coefs: c,
        axial,
        tapered,
        pot,
    })
}

/// One note for each kind of difference, naming the members.
fn push_notes(s: &Said, nm: &Val, notes: &mut Vec<Note>) {
    let ids = |v: &[i64]| v.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(", ");
    for (list, text) in [
        (&s.varied, "their coefficients vary along them (the two ends' member-based coefficients, or the depth table over their depth): vfmoor takes the mean of the two ends, or the depth table's value at the member's middle"),
        (&s.joints_differ, "their two joints have different axial coefficients: vfmoor's member takes their mean at both ends"),
        (&s.taper, "they taper and their own axial coefficients differ from their joints': vfmoor's member uses the joints' on its taper too"),
        (&s.axial_pressure, "vfmoor leaves out the axial dynamic pressure (AxCp, on the ends and tapers) of members outside the potential-flow model"),
        (&s.shared_ends, "they share a joint with another member and have end (axial) terms: vfmoor applies each member's ends by its own area, where HydroDyn nets the areas meeting at a joint"),
        (&s.overlap, "JointOvrlp is not 0 at their joints: vfmoor does not remove overlaps"),
    ] {
        if !list.is_empty() {
            notes.push(super::hydrodyn::note(nm, format!("members {}: {text}", ids(list))));
        }
    }
}

/// Filled members and marine growth: not carried over.
fn group_notes(hd: &Source, notes: &mut Vec<Note>) -> Result<(), Error> {
    for (key, text) in [
        ("NFillGroups", "the filled members (ballast) are not carried over: their fluid's mass and weight are not in [[bodies]] (ElastoDyn's PtfmMass may need it added)"),
        ("NMGDepths", "marine growth is not carried over (no added mass, weight or drag diameter)"),
    ] {
        if let Some(v) = hd.find(key) {
            let n = v.count()?;
            if n > 0 {
                notes.push(super::hydrodyn::note(&v, format!("{key} = {n}: {text}")));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    /// A HydroDyn v4 member section: a column (simple coefficients, in the potential flow) and
    /// a brace (member-based coefficients, its ends' drag 0.6 and 0.8), a heave plate's axial set
    /// at the keel joint, and a depth table.
    const HD: &str = "\
1   WaveDisp  - displaced
2   NAxCoef   - axial sets
AxCoefID  AxCd  AxCa  AxCp
(-)  (-)  (-)  (-)
1  0.0  0.0  1.0
2  9.6  0.5  1.0
3   NJoints   - joints
JointID  Jointxi  Jointyi  Jointzi  JointAxID  JointOvrlp
(-)  (m)  (m)  (m)  (-)  (-)
1  0.0  0.0  -20.0  2  0
2  0.0  0.0  10.0  1  0
3  10.0  0.0  -20.0  1  0
2   NPropSets  - sets
PropSetID  PropD  PropThck
(-)  (m)  (m)
1  6.5  0.03
2  1.6  0.0175
SimplCd  SimplCdMG  SimplCa  SimplCaMG  SimplCp  SimplCpMG  SimplAxCd  SimplAxCdMG  SimplAxCa  SimplAxCaMG  SimplAxCp  SimplAxCpMG
(-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)
0.56  0  0.63  0  1.0  0  0  0  0  0  1.0  0
2   NCoefDpth  - depth table
Dpth  DpthCd  DpthCdMG  DpthCa  DpthCaMG  DpthCp  DpthCpMG  DpthAxCd  DpthAxCdMG  DpthAxCa  DpthAxCaMG  DpthAxCp  DpthAxCpMG
(m)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)
0  1.0  0  1.0  0  1.0  0  0  0  0  0  0  0
20  2.0  0  1.0  0  1.0  0  0  0  0  0  0  0
1   NCoefMembers  - member-based
MemberID  MemberCd1  MemberCd2  MemberCa1  MemberCa2  MemberCp1  MemberCp2  MemberAxCd1  MemberAxCd2  MemberAxCa1  MemberAxCa2  MemberAxCp1  MemberAxCp2
(-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)  (-)
2  0.6  0.8  1.0  1.0  1.0  1.0  0  0  0  0  0  0
3   NMembers  - members
MemberID  MJointID1  MJointID2  MPropSetID1  MPropSetID2  MDivSize  MCoefMod  MHstLMod  PropPot
(-)  (-)  (-)  (-)  (-)  (m)  (-)  (-)  (-)
1  1  2  1  1  1.0  1  1  TRUE
2  1  3  2  2  0.5  3  1  FALSE
3  3  1  2  2  0.5  2  1  FALSE
1   NFillGroups  - ballast
";

    fn value<'a>(e: &'a Entries, i: usize, key: &str) -> &'a Value {
        let x =
            e.0.iter()
                .find(|x| x.index == Some(i) && x.key == key && x.table == KEY);
        &x.unwrap_or_else(|| panic!("no members[{i}].{key}")).value
    }

    #[test]
    fn members_carry_the_tables_values() {
        let hd = Source::parse(HD, Path::new("hd.dat"), "HD");
        let (mut e, mut notes) = (Entries::default(), vec![]);
        // The reference point 1 m above the still-water level: joints 1 m lower in the body frame.
        put(&hd, Vector3::new(0.0, 0.0, 1.0), &mut e, &mut notes).unwrap();
        let f = |v: &Value| v.as_float().unwrap();
        let arr = |v: &Value| v.as_array().unwrap().iter().map(f).collect::<Vec<_>>();
        assert_eq!(arr(value(&e, 0, "a")), vec![0.0, 0.0, -21.0]);
        assert_eq!(arr(value(&e, 0, "b")), vec![0.0, 0.0, 9.0]);
        assert_eq!(f(value(&e, 0, "diameter")), 6.5);
        assert_eq!([0, 1, 2].map(|i| f(value(&e, i, "strip_length"))), [1.0, 0.5, 0.5]);
        // The column: the simple coefficients, the mean of its joints' axial sets (9.6 and 0).
        assert_eq!(["cd", "ca", "cp"].map(|k| f(value(&e, 0, k))), [0.56, 0.63, 1.0]);
        assert_eq!((f(value(&e, 0, "cd_axial")), f(value(&e, 0, "ca_axial"))), (4.8, 0.25));
        assert_eq!(value(&e, 0, "pot").as_bool(), Some(true));
        // The brace: the mean of its ends' member-based drag; the third member: the depth table
        // at its middle, 20 m deep (joint 3 and 1 both at -20 m): Cd 2.0.
        assert_eq!(f(value(&e, 1, "cd")), 0.7);
        assert_eq!(f(value(&e, 2, "cd")), 2.0);
        let said: String = notes.iter().map(|n| n.text.clone()).collect::<Vec<_>>().join("\n");
        println!("{said}");
        for part in [
            "members 2:",
            "members 1, 2, 3: their two joints",
            "NFillGroups = 1",
            "share a joint",
        ] {
            assert!(said.contains(part), "{part}: {said}");
        }
        assert!(e
            .0
            .iter()
            .any(|x| x.key == "wave_kinematics" && x.value.as_str() == Some("displaced")));
    }
}
