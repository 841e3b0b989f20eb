//! The output channels of a run and how a row of them is filled: one layout for prescribed-motion
//! and coupled runs, made of blocks in a fixed order per kind of run.

use crate::line::kernel::EndForces;
use crate::line::network::End;
use crate::line::MooringSystem;

/// A group of channels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Block {
    /// `FairTen1..n` [N]: the magnitude of each line's pull on the platform.
    FairTen,
    /// `AnchTen1..n` [N]: the bottom element's axial force.
    AnchTen,
    /// `FairFx1, FairFy1, FairFz1, ...` [N]: each line's pull on the platform, global.
    FairForce,
    /// `PtfmSurge..PtfmYaw` [m, deg]: the platform reference point's offsets.
    Platform,
    /// `WaveElev` [m]: the free surface at the origin.
    WaveElev,
    /// `RotThrust` [N] and `RotSpeed` [rpm].
    Rotor,
    /// `Point<name>Px, Py, Pz` [m] and `Fx, Fy, Fz` [N] of every named point: its position and
    /// the net force of its lines on it.
    Points,
}

const PLATFORM: [&str; 6] = ["PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll", "PtfmPitch", "PtfmYaw"];

/// What one row is made of at one output time.
#[derive(Clone, Copy, Debug)]
pub struct Frame<'a> {
    /// End forces of the realization's lines.
    pub forces: &'a [EndForces],
    /// Platform offsets surge, sway, heave [m], roll, pitch, yaw [deg].
    pub dofs: [f64; 6],
    /// Free-surface elevation at the origin [m].
    pub wave_elevation: f64,
    /// Rotor thrust [N] and speed [rpm].
    pub thrust: f64,
    pub rotor_rpm: f64,
}

/// The channels of a run with `n_lines` lines, in CSV column order (after `time`).
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    blocks: Vec<Block>,
    n_lines: usize,
    /// The line ends attached to each named point (the first gives its position).
    points: Vec<Vec<(usize, End)>>,
    names: Vec<String>,
}

impl Layout {
    fn new(mut blocks: Vec<Block>, sys: &MooringSystem) -> Layout {
        let n_lines = sys.lines.len();
        if !sys.points.is_empty() {
            blocks.insert(
                blocks.iter().position(|b| *b == Block::FairForce).map_or(0, |i| i + 1),
                Block::Points,
            );
        }
        let mut names = Vec::new();
        for b in &blocks {
            match b {
                Block::FairTen => names.extend((1..=n_lines).map(|i| format!("FairTen{i}"))),
                Block::AnchTen => names.extend((1..=n_lines).map(|i| format!("AnchTen{i}"))),
                Block::FairForce => {
                    for i in 1..=n_lines {
                        names.extend(["FairFx", "FairFy", "FairFz"].iter().map(|n| format!("{n}{i}")));
                    }
                }
                Block::Platform => names.extend(PLATFORM.iter().map(|s| s.to_string())),
                Block::WaveElev => names.push("WaveElev".into()),
                Block::Rotor => names.extend(["RotThrust", "RotSpeed"].iter().map(|s| s.to_string())),
                Block::Points => {
                    for p in &sys.points {
                        names.extend(
                            ["Px", "Py", "Pz", "Fx", "Fy", "Fz"]
                                .iter()
                                .map(|c| format!("Point{}{c}", p.name)),
                        );
                    }
                }
            }
        }
        Layout {
            blocks,
            n_lines,
            points: sys.points.iter().map(|p| p.attached.clone()).collect(),
            names,
        }
    }

    /// A prescribed-motion run: line tensions and forces, then the prescribed offsets, and the
    /// wave elevation when there are waves.
    pub fn prescribed(sys: &MooringSystem, waves: bool) -> Layout {
        let mut blocks = vec![Block::FairTen, Block::AnchTen, Block::FairForce, Block::Platform];
        if waves {
            blocks.push(Block::WaveElev);
        }
        Layout::new(blocks, sys)
    }

    /// A coupled run: the platform and the sea, the lines, the rotor.
    pub fn coupled(sys: &MooringSystem) -> Layout {
        Layout::new(
            vec![
                Block::Platform,
                Block::WaveElev,
                Block::FairTen,
                Block::AnchTen,
                Block::FairForce,
                Block::Rotor,
            ],
            sys,
        )
    }

    /// Channel names, in column order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Number of channels.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Whether there are no channels (never, for a case with lines).
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// Writes `frame` into `row` (`len()` values, column order).
    pub fn fill(&self, frame: &Frame<'_>, row: &mut [f64]) {
        debug_assert_eq!(frame.forces.len(), self.n_lines);
        let mut at = 0;
        for b in &self.blocks {
            match b {
                Block::FairTen => {
                    for f in frame.forces {
                        row[at] = f.fairlead.norm();
                        at += 1;
                    }
                }
                Block::AnchTen => {
                    for f in frame.forces {
                        row[at] = f.anchor_tension;
                        at += 1;
                    }
                }
                Block::FairForce => {
                    for f in frame.forces {
                        row[at..at + 3].copy_from_slice(&f.fairlead.to_array());
                        at += 3;
                    }
                }
                Block::Platform => {
                    row[at..at + 6].copy_from_slice(&frame.dofs);
                    at += 6;
                }
                Block::WaveElev => {
                    row[at] = frame.wave_elevation;
                    at += 1;
                }
                Block::Rotor => {
                    row[at] = frame.thrust;
                    row[at + 1] = frame.rotor_rpm;
                    at += 2;
                }
                Block::Points => {
                    for attached in &self.points {
                        let (l0, e0) = attached[0];
                        let f = &frame.forces[l0];
                        let x = if e0 == End::A { f.at_a } else { f.at_b };
                        let net = attached.iter().fold(crate::vec3::V3::ZERO, |acc, &(l, e)| {
                            acc + if e == End::A {
                                frame.forces[l].anchor
                            } else {
                                frame.forces[l].fairlead
                            }
                        });
                        row[at..at + 3].copy_from_slice(&x.to_array());
                        row[at + 3..at + 6].copy_from_slice(&net.to_array());
                        at += 6;
                    }
                }
            }
        }
    }
}
