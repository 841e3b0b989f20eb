//! The shapes of a run's lines: per line, node positions and segment tensions every output time
//! (CSV, or binary with `lines/index.json` describing it), VTK polylines for ParaView, and the
//! range graph (OrcaFlex's: the extremes of tension and node height along the arc length).

use crate::case::spec::LineFormat;
use crate::line::shape::{node_tensions, segment_tensions};
use crate::line::MooringSystem;
use crate::output::{write_atomic, RunningStats};
use crate::vec3::V3;
use crate::Error;
use serde::Serialize;
use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// The first 8 bytes of a binary line file.
pub const BINARY_MAGIC: &[u8; 8] = b"VFMLINE1";

/// `lines/index.json`: what each line file holds.
#[derive(Serialize)]
struct Index {
    format: LineFormat,
    /// Per record: `time`, then `x, y, z` of nodes 0..=N (end A first), then the tensions of
    /// segments 1..=N (segment k joins nodes k-1 and k).
    record: &'static str,
    lines: Vec<IndexLine>,
}

#[derive(Serialize)]
struct IndexLine {
    line: usize,
    file: String,
    nodes: usize,
    segments: usize,
    /// Values per record: 1 + 3 (N + 1) + N.
    values_per_record: usize,
    /// Unstretched arc length of each node from end A [m].
    node_arc_length: Vec<f64>,
}

/// Extremes along one line over the statistics window.
struct Range {
    tension: Vec<RunningStats>,
    height: Vec<RunningStats>,
}

/// The writers of the selected lines' shapes.
pub struct LineShapes {
    dir: PathBuf,
    lines: Vec<usize>,
    format: LineFormat,
    files: Vec<BufWriter<File>>,
    paths: Vec<PathBuf>,
    ranges: Vec<Range>,
    stats_from: f64,
    vtk: bool,
    frames: Vec<(f64, String)>,
    seabed_z: f64,
    extent: f64,
    seg: Vec<f64>,
    nodes: Vec<f64>,
    text: String,
}

impl LineShapes {
    /// Creates `dir/lines/` with a file per line of `lines` (0-based), and `dir/vtk/` with `vtk`.
    pub fn create(
        sys: &MooringSystem,
        dir: &Path,
        lines: &[usize],
        format: LineFormat,
        vtk: bool,
        stats_from: f64,
    ) -> Result<LineShapes, Error> {
        let ldir = dir.join("lines");
        std::fs::create_dir_all(&ldir).map_err(|e| Error::io(&ldir, e))?;
        if vtk {
            let v = dir.join("vtk");
            std::fs::create_dir_all(&v).map_err(|e| Error::io(&v, e))?;
        }
        let (mut files, mut paths, mut index) = (vec![], vec![], vec![]);
        for &l in lines {
            let p = &sys.lines[l];
            let ext = if format == LineFormat::Csv { "csv" } else { "bin" };
            let name = format!("line{}.{ext}", l + 1);
            let path = ldir.join(&name);
            let mut f = BufWriter::new(File::create(&path).map_err(|e| Error::io(&path, e))?);
            let n = p.segments;
            let values = 1 + 3 * (n + 1) + n;
            let head = match format {
                LineFormat::Csv => {
                    let mut h = String::from("time");
                    for j in 0..=n {
                        let _ = write!(h, ",x{j},y{j},z{j}");
                    }
                    for k in 1..=n {
                        let _ = write!(h, ",T{k}");
                    }
                    h.push('\n');
                    h.into_bytes()
                }
                LineFormat::Binary => [&BINARY_MAGIC[..], &(values as u64).to_le_bytes()].concat(),
            };
            f.write_all(&head).map_err(|e| Error::io(&path, e))?;
            index.push(IndexLine {
                line: l + 1,
                file: name,
                nodes: n + 1,
                segments: n,
                values_per_record: values,
                node_arc_length: (0..=n).map(|j| j as f64 * p.l0).collect(),
            });
            files.push(f);
            paths.push(path);
        }
        let idx = Index {
            format,
            record: "time, then x y z of nodes 0..=N (end A first) [m], then the tension of segments 1..=N [N]",
            lines: index,
        };
        let json = serde_json::to_vec_pretty(&idx).expect("serializable");
        write_atomic(&ldir.join("index.json"), &json)?;
        // The seabed drawn as a square around everything at rest.
        let extent = sys
            .lines
            .iter()
            .flat_map(|p| p.ends.iter().map(|e| e.position.x.abs().max(e.position.y.abs())))
            .fold(10.0, f64::max)
            * 1.2;
        Ok(LineShapes {
            dir: dir.to_path_buf(),
            ranges: lines
                .iter()
                .map(|&l| Range {
                    tension: vec![RunningStats::default(); sys.lines[l].segments + 1],
                    height: vec![RunningStats::default(); sys.lines[l].segments + 1],
                })
                .collect(),
            lines: lines.to_vec(),
            format,
            files,
            paths,
            stats_from,
            vtk,
            frames: vec![],
            seabed_z: sys.seabed.z,
            extent,
            seg: vec![],
            nodes: vec![],
            text: String::new(),
        })
    }

    /// Records the shapes at time `t` from one realization's node positions `x`.
    pub fn record(&mut self, sys: &MooringSystem, t: f64, x: &[V3]) -> Result<(), Error> {
        let steady = t >= self.stats_from - 1e-9;
        for (i, &l) in self.lines.iter().enumerate() {
            let p = &sys.lines[l];
            let off = sys.node_offset[l];
            let xs = &x[off..off + p.segments + 1];
            segment_tensions(p, xs, &mut self.seg);
            let path = &self.paths[i];
            let f = &mut self.files[i];
            match self.format {
                LineFormat::Csv => {
                    self.text.clear();
                    let _ = write!(self.text, "{t:.6}");
                    for n in xs {
                        let _ = write!(self.text, ",{},{},{}", n.x, n.y, n.z);
                    }
                    for s in &self.seg {
                        let _ = write!(self.text, ",{s}");
                    }
                    self.text.push('\n');
                    f.write_all(self.text.as_bytes()).map_err(|e| Error::io(path, e))?;
                }
                LineFormat::Binary => {
                    let mut rec: Vec<f64> = vec![t];
                    rec.extend(xs.iter().flat_map(|n| n.to_array()));
                    rec.extend_from_slice(&self.seg);
                    let bytes: Vec<u8> = rec.iter().flat_map(|v| v.to_le_bytes()).collect();
                    f.write_all(&bytes).map_err(|e| Error::io(path, e))?;
                }
            }
            f.flush().map_err(|e| Error::io(path, e))?;
            if steady {
                node_tensions(&self.seg, &mut self.nodes);
                let r = &mut self.ranges[i];
                for (j, n) in xs.iter().enumerate() {
                    r.tension[j].push(self.nodes[j]);
                    r.height[j].push(n.z);
                }
            }
        }
        if self.vtk {
            self.vtk_frame(sys, t, x)?;
        }
        Ok(())
    }

    /// One `.vtp` file: the lines as polylines with their node tensions, and the seabed.
    fn vtk_frame(&mut self, sys: &MooringSystem, t: f64, x: &[V3]) -> Result<(), Error> {
        let name = format!("vtk/frame_{:06}.vtp", self.frames.len());
        let mut pts: Vec<V3> = vec![];
        let mut ten: Vec<f64> = vec![];
        let mut conn: Vec<usize> = vec![];
        let mut offs: Vec<usize> = vec![];
        for &l in &self.lines {
            let p = &sys.lines[l];
            let off = sys.node_offset[l];
            let xs = &x[off..off + p.segments + 1];
            segment_tensions(p, xs, &mut self.seg);
            node_tensions(&self.seg, &mut self.nodes);
            conn.extend(pts.len()..pts.len() + xs.len());
            offs.push(conn.len());
            pts.extend_from_slice(xs);
            ten.extend_from_slice(&self.nodes);
        }
        let (e, z) = (self.extent, self.seabed_z);
        let bed = pts.len();
        pts.extend([
            V3::new(-e, -e, z),
            V3::new(e, -e, z),
            V3::new(e, e, z),
            V3::new(-e, e, z),
        ]);
        ten.extend([0.0; 4]);
        let s = &mut self.text;
        s.clear();
        s.push_str("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n");
        let _ = writeln!(
            s,
            "<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" NumberOfPolys=\"1\">",
            pts.len(),
            self.lines.len()
        );
        s.push_str("<PointData Scalars=\"tension\">\n<DataArray type=\"Float64\" Name=\"tension\" format=\"ascii\">\n");
        join(s, ten.iter());
        s.push_str("</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
        join(s, pts.iter().flat_map(|p| p.to_array()).collect::<Vec<_>>().iter());
        s.push_str(
            "</DataArray>\n</Points>\n<Lines>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n",
        );
        join(s, conn.iter());
        s.push_str("</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
        join(s, offs.iter());
        s.push_str(
            "</DataArray>\n</Lines>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n",
        );
        join(s, (bed..bed + 4).collect::<Vec<_>>().iter());
        s.push_str(
            "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n4\n</DataArray>\n</Polys>\n",
        );
        s.push_str("</Piece>\n</PolyData>\n</VTKFile>\n");
        let path = self.dir.join(&name);
        std::fs::write(&path, s.as_bytes()).map_err(|e| Error::io(&path, e))?;
        self.frames.push((t, name));
        Ok(())
    }

    /// Writes the range graphs (`lines/range_line<n>.csv` and `.png`) and the VTK index
    /// (`lines.pvd`) of what was recorded.
    pub fn finish(&self, sys: &MooringSystem) -> Result<Vec<PathBuf>, Error> {
        let mut written = vec![];
        for (i, &l) in self.lines.iter().enumerate() {
            let p = &sys.lines[l];
            let r = &self.ranges[i];
            let mut csv = String::from("arc_length,tension_min,tension_max,tension_mean,z_min,z_max,z_mean\n");
            let mut rows = vec![];
            for j in 0..=p.segments {
                let (Some(t), Some(h)) = (r.tension[j].finish(), r.height[j].finish()) else {
                    continue;
                };
                let s = j as f64 * p.l0;
                let _ = writeln!(csv, "{s},{},{},{},{},{},{}", t.min, t.max, t.mean, h.min, h.max, h.mean);
                rows.push([s, t.min, t.max, t.mean, h.min, h.max, h.mean]);
            }
            let path = self.dir.join(format!("lines/range_line{}.csv", l + 1));
            write_atomic(&path, csv.as_bytes())?;
            written.push(path);
            if !rows.is_empty() {
                let png = self.dir.join(format!("lines/range_line{}.png", l + 1));
                let title = format!("line {} range graph, t >= {} s", l + 1, self.stats_from);
                crate::plot::plot_range(&rows, &title, &png)?;
                written.push(png);
            }
        }
        if self.vtk {
            let mut s =
                String::from("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n");
            for (t, f) in &self.frames {
                let _ = writeln!(s, "<DataSet timestep=\"{t}\" part=\"0\" file=\"{f}\"/>");
            }
            s.push_str("</Collection>\n</VTKFile>\n");
            let path = self.dir.join("lines.pvd");
            write_atomic(&path, s.as_bytes())?;
            written.push(path);
        }
        Ok(written)
    }
}

/// Writes `values` space-separated, ten to a line.
fn join<'a, T: std::fmt::Display + 'a>(s: &mut String, values: impl Iterator<Item = &'a T>) {
    for (i, v) in values.enumerate() {
        let _ = write!(s, "{v}{}", if i % 10 == 9 { '\n' } else { ' ' });
    }
    s.push('\n');
}
