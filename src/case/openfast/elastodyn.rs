//! ElastoDyn's model as vfmoor's rigid turbine: the platform, the tower (its tower file's
//! TMassDen), the yaw bearing, the nacelle, the hub and the blades (their blade files' BMassDen,
//! coned and tilted) as `[[bodies]]`, as `cases/iea15_volturnus.toml` forms them, about the
//! platform reference point (PtfmRefzt above the still-water level); the initial platform
//! offsets as `[initial]`. The tower's and blades' flexibility is noted, not carried over.

use super::entries::{array, Entries, Note};
use super::lex::{Source, Val};
use super::rigid::{self, Blade, Body, Rotor};
use super::table::Table;
use crate::Error;
use nalgebra::{Matrix3, Vector3};

/// What the rest of the model takes from ElastoDyn.
pub struct Turbine {
    /// The platform reference point, from the still-water level [m].
    pub reference: Vector3<f64>,
    /// What `[rotor]` would be: its keys and values, for the note on aerodynamics.
    pub rotor: String,
}

/// The inputs read, with where they came from.
fn froms(vals: &[&Val]) -> String {
    let label = vals.first().map(|v| v.src.label.clone()).unwrap_or_default();
    let each: Vec<String> = vals.iter().map(|v| format!("line {} {}", v.line(), v.key)).collect();
    format!("{label} {}", each.join(", "))
}

/// A number input and its value.
fn num<'a>(ed: &'a Source, key: &str) -> Result<(f64, Val<'a>), Error> {
    let v = ed.get(key)?;
    Ok((v.f64()?, v))
}

/// A number input ElastoDyn added in a later version, `default` where the file has none.
fn num_or(ed: &Source, key: &str, default: f64) -> Result<f64, Error> {
    ed.find(key).map_or(Ok(default), |v| v.f64())
}

/// The platform reference point: PtfmRefzt (and OpenFAST 5's PtfmRefxt, PtfmRefyt).
fn reference(ed: &Source) -> Result<Vector3<f64>, Error> {
    Ok(Vector3::new(
        num_or(ed, "PtfmRefxt", 0.0)?,
        num_or(ed, "PtfmRefyt", 0.0)?,
        num(ed, "PtfmRefzt")?.0,
    ))
}

/// The platform: PtfmMass at PtfmCM, its inertias about its centre (and the products of the
/// versions that give them, each -integral of x y dm as ElastoDyn defines PtfmXYIner).
fn platform(ed: &Source, r: Vector3<f64>) -> Result<Body, Error> {
    let (m, mv) = num(ed, "PtfmMass")?;
    let (x, xv) = num(ed, "PtfmCMxt")?;
    let (y, yv) = num(ed, "PtfmCMyt")?;
    let (z, zv) = num(ed, "PtfmCMzt")?;
    let (ixx, rv) = num(ed, "PtfmRIner")?;
    let (iyy, pv) = num(ed, "PtfmPIner")?;
    let (izz, wv) = num(ed, "PtfmYIner")?;
    let (xy, xz, yz) = (
        num_or(ed, "PtfmXYIner", 0.0)?,
        num_or(ed, "PtfmXZIner", 0.0)?,
        num_or(ed, "PtfmYZIner", 0.0)?,
    );
    let products = if ed.find("PtfmXYIner").is_some() {
        ", PtfmXYIner, PtfmXZIner, PtfmYZIner"
    } else {
        ""
    };
    Ok(Body {
        name: "platform",
        mass: m,
        cm: Vector3::new(x, y, z) - r,
        inertia: Matrix3::new(ixx, xy, xz, xy, iyy, yz, xz, yz, izz),
        from: [
            format!("[kg] {}", mv.from()),
            format!("[m] {} less the reference point", froms(&[&xv, &yv, &zv])),
            format!("[kg m2] {}{products}", froms(&[&rv, &pv, &wv])),
        ],
    })
}

/// A station table of a tower or blade file: its fractions and mass densities (times the
/// file's mass factor), checked.
fn stations(src: &Source, count: &str, frac: &str, factor: &str) -> Result<(Vec<f64>, Vec<f64>, String), Error> {
    let n = src.get(count)?;
    let t = Table::at_header(src, frac, n.count()?, n.index + 1)?;
    let dens_col = if frac == "HtFract" { "TMassDen" } else { "BMassDen" };
    let adj = num_or(src, factor, 1.0)?;
    let (mut f, mut m) = (vec![], vec![]);
    for r in 0..t.len() {
        let (x, d) = (t.num(r, frac)?, t.num(r, dens_col)?);
        if d < 0.0 || f.last().is_some_and(|&p| x <= p) || !(0.0..=1.0).contains(&x) {
            return Err(t.err(
                r,
                frac,
                format!("{frac} = {x}, {dens_col} = {d}: not a station table"),
                format!("give {frac} rising from 0 to 1 and {dens_col} of 0 kg/m or more"),
            ));
        }
        f.push(x);
        m.push(d * adj);
    }
    if f.len() < 2 {
        return Err(n.err("gives fewer than 2 stations", "give at least two stations, at 0 and 1"));
    }
    let from = format!(
        "{} lines {}-{} {dens_col} x {factor}",
        src.label,
        t.line(0),
        t.line(t.len() - 1)
    );
    Ok((f, m, from))
}

/// The tower: its file's TMassDen from TowerBsHt to TowerHt, a line mass on the tower axis.
fn tower(ed: &Source, r: Vector3<f64>) -> Result<Body, Error> {
    let (top, tv) = num(ed, "TowerHt")?;
    let (base, bv) = num(ed, "TowerBsHt")?;
    let file = Source::read_named(&ed.get("TwrFile")?, "ED tower")?;
    let (f, m, from) = stations(&file, "NTwInpSt", "HtFract", "AdjTwMa")?;
    let h = top - base;
    let zs: Vec<f64> = f.iter().map(|x| (base - r.z) + x * h).collect();
    let mut b = rigid::tower(&zs, &m, Default::default());
    let span = froms(&[&tv, &bv]);
    b.from = [
        format!("[kg] {from}, {span}"),
        format!("[m] on the tower axis ({span})"),
        "[kg m2] a line mass (no inertia about its own axis)".into(),
    ];
    Ok(b)
}

/// The rotor's geometry: the shaft tilt, overhang and apex above the tower top.
fn rotor_geometry(ed: &Source, r: Vector3<f64>) -> Result<(Rotor, String), Error> {
    let (top, tv) = num(ed, "TowerHt")?;
    let (t2s, sv) = num(ed, "Twr2Shft")?;
    let (oh, ov) = num(ed, "OverHang")?;
    let (tilt, lv) = num(ed, "ShftTilt")?;
    let yaw = num_or(ed, "NacYaw", 0.0)?;
    let rotor = Rotor::new(top - r.z, t2s, oh, tilt.to_radians(), yaw.to_radians());
    Ok((rotor, froms(&[&tv, &sv, &ov, &lv])))
}

/// The blade files: BldFile(k) (OpenFAST 3 and later) or BldFilek (earlier).
fn blade_file(ed: &Source, k: usize) -> Result<Val<'_>, Error> {
    match ed.find(&format!("BldFile{k}")) {
        Some(v) => Ok(v),
        None => ed.get(&format!("BldFile({k})")),
    }
}

/// The blades: each its file's BMassDen from HubRad to TipRad along its coned span axis, with its
/// tip mass; and the spin inertia of the blades and the hub about the shaft.
fn blades(ed: &Source, rotor: &Rotor, n: usize, hub_iner: f64) -> Result<(Body, f64), Error> {
    let (tip, tipv) = num(ed, "TipRad")?;
    let (root, rootv) = num(ed, "HubRad")?;
    if !(tip > root && root >= 0.0) {
        return Err(tipv.err(format!("= {tip} m with HubRad = {root} m"), "give TipRad above HubRad"));
    }
    let az0 = num_or(ed, "Azimuth", 0.0)? - num_or(ed, "AzimB1Up", 0.0)?;
    let mut pts = vec![];
    let mut from = vec![];
    for k in 1..=n {
        let cone = num(ed, &format!("PreCone({k})"))?.0.to_radians();
        let file = Source::read_named(&blade_file(ed, k)?, &format!("ED blade {k}"))?;
        let (f, m, src) = stations(&file, "NBlInpSt", "BlFract", "AdjBlMs")?;
        let phi = (az0 + 360.0 * (k - 1) as f64 / n as f64).to_radians();
        let blade = Blade {
            rs: f.iter().map(|x| root + x * (tip - root)).collect(),
            dens: m,
            axis: rotor.span_axis(phi, cone),
            tip_mass: num_or(ed, &format!("TipMass({k})"), 0.0)?,
            tip,
        };
        pts.extend(rigid::blade_points(&blade, rotor.apex));
        from.push(src);
    }
    let spin = rigid::spin_inertia(&pts, rotor.apex, rotor.c1) + hub_iner;
    let span = froms(&[&rootv, &tipv]);
    let geometry = format!("{span}, PreCone, ShftTilt, Azimuth");
    let body = rigid::point_masses(
        "blades",
        &pts,
        Matrix3::zeros(),
        [
            format!("[kg] {} ({span}), TipMass", from.join("; ")),
            format!("[m] {geometry}"),
            format!("[kg m2] {geometry}"),
        ],
    );
    Ok((body, spin))
}

/// The yaw bearing at the tower top, the nacelle (its inertia about the yaw axis, less its own
/// centre's parallel-axis term) and the hub (HubIner about the shaft).
fn top_mass(ed: &Source, r: Vector3<f64>, rotor: &Rotor, rotor_from: &str) -> Result<[Body; 3], Error> {
    let (top, tv) = num(ed, "TowerHt")?;
    let (yb, ybv) = num(ed, "YawBrMass")?;
    let (nm, nmv) = num(ed, "NacMass")?;
    let (ny, nyv) = num(ed, "NacYIner")?;
    let (x, xv) = num(ed, "NacCMxn")?;
    let (y, yv) = num(ed, "NacCMyn")?;
    let (z, zv) = num(ed, "NacCMzn")?;
    let (hm, hmv) = num(ed, "HubMass")?;
    let (hi, hiv) = num(ed, "HubIner")?;
    let (hcm, hcv) = num(ed, "HubCM")?;
    let [xn, yn, zn] = rigid::nacelle_axes(num_or(ed, "NacYaw", 0.0)?.to_radians());
    let tower_top = Vector3::new(0.0, 0.0, top - r.z);
    let own_yaw = ny - nm * (x * x + y * y);
    let c1 = rotor.c1;
    let bearing = Body {
        name: "yaw bearing",
        mass: yb,
        cm: tower_top,
        inertia: Matrix3::zeros(),
        from: [
            format!("[kg] {}", ybv.from()),
            format!("[m] {}", tv.from()),
            "[kg m2] none".into(),
        ],
    };
    let nacelle = Body {
        name: "nacelle",
        mass: nm,
        cm: tower_top + xn * x + yn * y + zn * z,
        inertia: Matrix3::from_diagonal(&Vector3::new(0.0, 0.0, own_yaw)),
        from: [
            format!("[kg] {}", nmv.from()),
            format!("[m] {} from the tower top", froms(&[&xv, &yv, &zv])),
            format!("[kg m2] {} less NacMass (NacCMxn^2 + NacCMyn^2)", nyv.from()),
        ],
    };
    let hub = Body {
        name: "hub",
        mass: hm,
        cm: rotor.apex + c1 * hcm,
        inertia: c1 * c1.transpose() * hi,
        from: [
            format!("[kg] {}", hmv.from()),
            format!("[m] {} from the rotor apex ({rotor_from})", hcv.from()),
            format!("[kg m2] {} about the shaft", hiv.from()),
        ],
    };
    Ok([bearing, nacelle, hub])
}

/// The bodies of ElastoDyn's model, and the rotor's spin inertia about the shaft.
pub fn bodies(ed: &Source) -> Result<(Vec<Body>, Rotor, f64), Error> {
    if let Some(f) = ed.find("Furling") {
        if f.flag()? {
            return Err(f.err("= True: vfmoor does not model a furling turbine", "set Furling = False"));
        }
    }
    let nb = ed.get("NumBl")?;
    let n = nb.int()?;
    if !(2..=3).contains(&n) {
        return Err(nb.err(format!("= {n}: ElastoDyn models 2 or 3 blades"), "give NumBl = 2 or 3"));
    }
    let r = reference(ed)?;
    let (rotor, rotor_from) = rotor_geometry(ed, r)?;
    let [bearing, nacelle, hub] = top_mass(ed, r, &rotor, &rotor_from)?;
    let (blades, spin) = blades(ed, &rotor, n as usize, num(ed, "HubIner")?.0)?;
    Ok((
        vec![platform(ed, r)?, tower(ed, r)?, bearing, nacelle, hub, blades],
        rotor,
        spin,
    ))
}

/// `[[bodies]]` from ElastoDyn, with the notes on what the rigid turbine leaves out.
pub fn put(ed: &Source, e: &mut Entries, notes: &mut Vec<Note>) -> Result<Turbine, Error> {
    let (bodies, rotor, spin) = bodies(ed)?;
    for (i, b) in bodies.iter().enumerate() {
        put_body(e, i, b);
    }
    flexibility(ed, notes)?;
    let tip = num(ed, "TipRad")?.0;
    let cone = num(ed, "PreCone(1)")?.0.to_radians();
    let rpm = num_or(ed, "RotSpeed", 0.0)?;
    let a = rotor.apex;
    Ok(Turbine {
        reference: reference(ed)?,
        rotor: format!(
            "hub = [{:.4}, {:.4}, {:.4}] (the rotor apex), diameter = {:.3} (2 TipRad cos PreCone), spin_inertia = \
             {spin:.6e} (the hub and blades about the shaft), rpm = {rpm} (RotSpeed)",
            a.x,
            a.y,
            a.z,
            2.0 * tip * cone.cos()
        ),
    })
}

/// One body as `[[bodies]]` element `i`: its inertia as Ixx, Iyy, Izz and, where the tensor has
/// them, the products (each the integral of x y dm, the tensor's -J_xy).
fn put_body(e: &mut Entries, i: usize, b: &Body) {
    let j = &b.inertia;
    let mut inertia = vec![j[(0, 0)], j[(1, 1)], j[(2, 2)]];
    let products = [-j[(0, 1)], -j[(0, 2)], -j[(1, 2)]];
    if products.iter().any(|&p| p != 0.0) {
        inertia.extend(products);
    }
    let name = toml::Value::String(b.name.into());
    e.put(
        "bodies",
        Some(i),
        "name",
        name,
        "ElastoDyn's rigid mass, about the platform reference point",
    );
    e.put("bodies", Some(i), "mass", toml::Value::Float(b.mass), b.from[0].clone());
    e.put("bodies", Some(i), "cm", array(b.cm.as_slice()), b.from[1].clone());
    e.put("bodies", Some(i), "inertia", array(&inertia), b.from[2].clone());
}

/// `[initial]`: PtfmSurge ... PtfmYaw [m, deg].
pub fn put_initial(ed: &Source, e: &mut Entries) -> Result<(), Error> {
    for (key, name, unit) in [
        ("surge", "PtfmSurge", "m"),
        ("sway", "PtfmSway", "m"),
        ("heave", "PtfmHeave", "m"),
        ("roll", "PtfmRoll", "deg"),
        ("pitch", "PtfmPitch", "deg"),
        ("yaw", "PtfmYaw", "deg"),
    ] {
        let (x, v) = num(ed, name)?;
        e.num("initial", key, x, format!("[{unit}] {}", v.from()));
    }
    Ok(())
}

/// The degrees of freedom and initial deflections of ElastoDyn that vfmoor's rigid turbine on a
/// free platform leaves out: one note for the flexible ones that are on, one for the platform's
/// that are off, one for the deflections given.
fn flexibility(ed: &Source, notes: &mut Vec<Note>) -> Result<(), Error> {
    let file = ed.path.display().to_string();
    let mut on = vec![];
    let mut first = None;
    for k in [
        "FlapDOF1", "FlapDOF2", "EdgeDOF", "PitchDOF", "TeetDOF", "DrTrDOF", "GenDOF", "YawDOF", "TwFADOF1",
        "TwFADOF2", "TwSSDOF1", "TwSSDOF2",
    ] {
        if let Some(v) = ed.find(k) {
            if v.flag()? {
                first.get_or_insert(v.line());
                on.push(v.key.clone());
            }
        }
    }
    if !on.is_empty() {
        notes.push(Note {
            file: file.clone(),
            line: first,
            key: None,
            text: format!(
                "{} = True: the flexibility of the blades, drivetrain, tower and yaw is not carried over: vfmoor's \
                 turbine is one rigid body (the masses in [[bodies]]) at a fixed rotor speed",
                on.join(", ")
            ),
        });
    }
    let mut off = vec![];
    let mut line = None;
    for k in [
        "PtfmSgDOF",
        "PtfmSwDOF",
        "PtfmHvDOF",
        "PtfmRDOF",
        "PtfmPDOF",
        "PtfmYDOF",
    ] {
        if let Some(v) = ed.find(k) {
            if !v.flag()? {
                line.get_or_insert(v.line());
                off.push(v.key.clone());
            }
        }
    }
    if !off.is_empty() {
        notes.push(Note {
            file: file.clone(),
            line,
            key: None,
            text: format!(
                "{} = False: vfmoor's platform moves in all six degrees of freedom (give a stiff \
                 platform.extra_stiffness to hold one)",
                off.join(", ")
            ),
        });
    }
    let mut bent = vec![];
    for k in ["OoPDefl", "IPDefl", "TTDspFA", "TTDspSS"] {
        if let Some(v) = ed.find(k) {
            if v.f64()? != 0.0 {
                bent.push(format!("{} = {} m (line {})", v.key, v.raw(), v.line()));
            }
        }
    }
    if !bent.is_empty() {
        notes.push(Note {
            file,
            line: None,
            key: None,
            text: format!(
                "the initial deflections {} are not carried over (the turbine is rigid)",
                bent.join(", ")
            ),
        });
    }
    Ok(())
}
