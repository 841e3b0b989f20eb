//! The ensemble's PNG plots: a fairlead tension time series (of a kept realization), the
//! histogram of maxima with the fitted Gumbel densities, a Gumbel probability plot, and the
//! rainflow range histogram.

use super::record::Record;
use crate::plot::{labelled_line, legend, plot, plot_err, read_run, register_font, tidy, COLOURS};
use crate::stats::gumbel::Gumbel;
use crate::Error;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

const BLUE_: RGBColor = COLOURS[0];
const RED_: RGBColor = COLOURS[1];
const GREEN_: RGBColor = COLOURS[2];

/// The fairlead tension with the largest mean maximum, and that channel's maxima [N].
pub fn governing_tension(records: &[Record]) -> Option<(String, Vec<f64>)> {
    let done: Vec<&Record> = records.iter().filter(|r| r.completed()).collect();
    let first = done.first()?;
    first
        .channels
        .iter()
        .enumerate()
        .filter(|(_, c)| c.name.starts_with("FairTen"))
        .map(|(i, c)| {
            let x: Vec<f64> = done
                .iter()
                .filter_map(|r| r.channels.get(i))
                .flat_map(|c| c.window_maxima.iter().copied())
                .collect();
            (c.name.clone(), x)
        })
        .filter(|(_, x)| !x.is_empty())
        .max_by(|a, b| {
            let m = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
            m(&a.1).total_cmp(&m(&b.1))
        })
}

/// Writes the plots into `dir/plots/` and returns their paths. `series` is a kept realization's
/// index and folder, if any.
pub fn write_all(
    dir: &Path,
    records: &[Record],
    range_bin: f64,
    series: Option<(usize, &Path)>,
) -> Result<Vec<PathBuf>, Error> {
    register_font();
    let pd = dir.join("plots");
    std::fs::create_dir_all(&pd).map_err(|e| Error::io(&pd, e))?;
    let mut out = vec![];
    if let Some((i, s)) = series {
        let run = read_run(s, &format!("realization {i}"))?;
        let chans: Vec<String> = run
            .header
            .iter()
            .filter(|h| h.starts_with("FairTen"))
            .cloned()
            .collect();
        let p = pd.join("tension_series.png");
        plot(
            &[run],
            &chans,
            0.0,
            &format!("Fairlead tensions of realization {i}"),
            &p,
        )?;
        out.push(p);
    }
    let Some((ch, maxima)) = governing_tension(records) else {
        return Ok(out);
    };
    // Maxima that (nearly) all agree, as a regular sea's do, have no distribution to draw.
    let (lo, hi) = maxima
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    if maxima.len() >= 2 && hi - lo > 1e-6 * hi.abs().max(1.0) {
        let p = pd.join("maxima_histogram.png");
        histogram_of_maxima(&ch, &maxima, &p)?;
        out.push(p);
        let p = pd.join("gumbel_probability.png");
        probability_plot(&ch, &maxima, &p)?;
        out.push(p);
    }
    let p = pd.join("rainflow_histogram.png");
    if rainflow_histogram(&ch, records, range_bin, &p)? {
        out.push(p);
    }
    Ok(out)
}

fn histogram_of_maxima(ch: &str, x: &[f64], out: &Path) -> Result<(), Error> {
    let kn: Vec<f64> = x.iter().map(|v| v * 1e-3).collect();
    let (lo, hi) = kn.iter().fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    let bins = ((kn.len() as f64).sqrt().ceil() as usize).clamp(5, 40);
    let w = ((hi - lo) / bins as f64).max(1e-6);
    let mut counts = vec![0usize; bins];
    for v in &kn {
        counts[(((v - lo) / w) as usize).min(bins - 1)] += 1;
    }
    let n = kn.len() as f64;
    let ml = Gumbel::max_likelihood(&kn);
    let mm = Gumbel::moments(&kn);
    let pdf = |g: &Gumbel, v: f64| {
        let z = (v - g.mu) / g.beta;
        (-z - (-z).exp()).exp() / g.beta
    };
    let (x0, x1) = (lo - 2.0 * w, hi + 2.0 * w);
    let ymax = counts
        .iter()
        .map(|&c| c as f64 / (n * w))
        .fold(0.0, f64::max)
        .max(pdf(&ml, ml.mu))
        * 1.15;
    let root = BitMapBackend::new(out, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(out, e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(format!("Maxima of {ch}: {} samples", kn.len()), ("sans-serif", 20))
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, 0.0..ymax)
        .map_err(|e| plot_err(out, e))?;
    chart
        .configure_mesh()
        .x_desc(format!("{ch} maximum [kN]"))
        .y_desc("probability density [1/kN]")
        .x_label_formatter(&|v| tidy(*v))
        .y_label_formatter(&|v| tidy(*v))
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| plot_err(out, e))?;
    chart
        .draw_series(counts.iter().enumerate().map(|(i, &c)| {
            let a = lo + i as f64 * w;
            Rectangle::new([(a, 0.0), (a + w, c as f64 / (n * w))], BLUE_.mix(0.4).filled())
        }))
        .map_err(|e| plot_err(out, e))?
        .label("sample")
        .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 20, y + 5)], BLUE_.mix(0.4).filled()));
    for (g, c, label) in [
        (ml, RED_, "Gumbel, maximum likelihood"),
        (mm, GREEN_, "Gumbel, moments"),
    ] {
        let pts: Vec<(f64, f64)> = (0..=200)
            .map(|i| x0 + (x1 - x0) * i as f64 / 200.0)
            .map(|v| (v, pdf(&g, v)))
            .collect();
        labelled_line(&mut chart, pts, c, label, out)?;
    }
    legend(&mut chart, SeriesLabelPosition::MiddleRight, out)?;
    root.present().map_err(|e| plot_err(out, e))
}

fn probability_plot(ch: &str, x: &[f64], out: &Path) -> Result<(), Error> {
    let mut kn: Vec<f64> = x.iter().map(|v| v * 1e-3).collect();
    kn.sort_by(f64::total_cmp);
    let n = kn.len();
    // Gringorten plotting positions, p_i = (i - 0.44) / (n + 0.12), suited to the Gumbel law.
    let pts: Vec<(f64, f64)> = kn
        .iter()
        .enumerate()
        .map(|(i, &v)| {
            let p = (i as f64 + 1.0 - 0.44) / (n as f64 + 0.12);
            (-(-p.ln()).ln(), v)
        })
        .collect();
    let ml = Gumbel::max_likelihood(&kn);
    let mm = Gumbel::moments(&kn);
    let (y0, y1) = (pts[0].0 - 0.5, pts[n - 1].0.max(4.6) + 0.3);
    let v = |g: &Gumbel, y: f64| g.mu + g.beta * y;
    let lo = kn[0].min(v(&ml, y0)).min(v(&mm, y0));
    let hi = kn[n - 1].max(v(&ml, y1)).max(v(&mm, y1));
    let pad = (hi - lo) * 0.05;
    let root = BitMapBackend::new(out, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(out, e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(format!("Gumbel probability plot of {ch} maxima"), ("sans-serif", 20))
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(y0..y1, (lo - pad)..(hi + pad))
        .map_err(|e| plot_err(out, e))?;
    chart
        .configure_mesh()
        .x_desc("reduced variate -ln(-ln p)  (p = 0.9: 2.25, p = 0.99: 4.60)")
        .y_desc(format!("{ch} maximum [kN]"))
        .x_label_formatter(&|v| tidy(*v))
        .y_label_formatter(&|v| tidy(*v))
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| plot_err(out, e))?;
    chart
        .draw_series(pts.iter().map(|&p| Circle::new(p, 3, BLUE_.filled())))
        .map_err(|e| plot_err(out, e))?
        .label("maxima (Gringorten positions)")
        .legend(|(x, y)| Circle::new((x + 10, y), 3, BLUE_.filled()));
    for (g, c, label) in [(ml, RED_, "maximum likelihood"), (mm, GREEN_, "moments")] {
        labelled_line(&mut chart, vec![(y0, v(&g, y0)), (y1, v(&g, y1))], c, label, out)?;
    }
    legend(&mut chart, SeriesLabelPosition::UpperLeft, out)?;
    root.present().map_err(|e| plot_err(out, e))
}

/// Cycles per hour of record in each range bin, summed over the completed realizations.
fn rainflow_histogram(ch: &str, records: &[Record], bin: f64, out: &Path) -> Result<bool, Error> {
    let mut hist: Vec<f64> = vec![];
    let mut hours = 0.0;
    for r in records.iter().filter(|r| r.completed()) {
        hours += r.record_seconds / 3600.0;
        if let Some(f) = r.fatigue.iter().find(|f| f.channel == ch) {
            if hist.len() < f.histogram.len() {
                hist.resize(f.histogram.len(), 0.0);
            }
            for (h, c) in hist.iter_mut().zip(&f.histogram) {
                *h += c;
            }
        }
    }
    if hist.is_empty() || hours <= 0.0 {
        return Ok(false);
    }
    let rate: Vec<f64> = hist.iter().map(|c| c / hours).collect();
    let top = rate.iter().cloned().fold(0.0, f64::max) * 3.0;
    let floor = rate.iter().cloned().filter(|&r| r > 0.0).fold(f64::MAX, f64::min) * 0.5;
    let bk = bin * 1e-3;
    let root = BitMapBackend::new(out, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(out, e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("Rainflow ranges of {ch}: {:.2} h of record", hours),
            ("sans-serif", 20),
        )
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..(rate.len() as f64 * bk), (floor..top).log_scale())
        .map_err(|e| plot_err(out, e))?;
    chart
        .configure_mesh()
        .x_desc("tension range [kN]")
        .y_desc("cycles per hour")
        .x_label_formatter(&|v| tidy(*v))
        .y_label_formatter(&|v| tidy(*v))
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| plot_err(out, e))?;
    chart
        .draw_series(rate.iter().enumerate().filter(|(_, &r)| r > 0.0).map(|(i, &r)| {
            let a = i as f64 * bk;
            Rectangle::new([(a, floor), (a + bk, r)], BLUE_.mix(0.6).filled())
        }))
        .map_err(|e| plot_err(out, e))?;
    root.present().map_err(|e| plot_err(out, e))?;
    Ok(true)
}
