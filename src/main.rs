//! `seatcomfort` command line: export the FMUs, regenerate the committed model
//! descriptions, run the default simulation and the benchmarks.

use seatcomfort::analysis::frf::Overlap;
use seatcomfort::analysis::peaks::{extrema, largest_peak, Kind};
use seatcomfort::analysis::scores::{frequency_score, LINEAR_DOMAIN_HZ};
use seatcomfort::analysis::plot::{Band, Curve, Plot};
use seatcomfort::analysis::shaker::{frequency_responses, FLOOR_ACCELERATION};
use seatcomfort::analysis::{csv, FrequencyResponse, ShakerTest, SineTest, Sweep};
use seatcomfort::importer::Fmu;
use seatcomfort::models;
use seatcomfort::vibration::analytical::{Parameters, Seat};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

const USAGE: &str = "usage: seatcomfort <command>
  export [--out DIR]          build every FMU as DIR/<modelIdentifier>.fmu (default: fmu/)
  model-description [--write] print (or write to modelDescription/) each generated modelDescription.xml
  demo                        export, then run the vibration FMU on both seats and compare with thesis 3.5
  shaker [--out DIR]          export, then the thesis 3.2 sweep through the multibody occupant on both seats: peaks, scores and\n                              L3-L4 loads next to the thesis's; CSV tables and an SVG of |H| in DIR (default: shaker/)
  bench [--steps N]           cost of one fmi2DoStep of the packaged HumanSeatVibration FMU";

fn repository() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The cdylib cargo built next to this executable.
fn fmu_binary() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let dir = exe.parent().ok_or("executable has no directory")?;
    let library = dir.join(format!("{}seatcomfort{}", std::env::consts::DLL_PREFIX, std::env::consts::DLL_SUFFIX));
    if library.exists() {
        Ok(library)
    } else {
        Err(format!("{} not found: build with `cargo build --release` first", library.display()))
    }
}

fn export(out: &Path) -> Result<Vec<PathBuf>, String> {
    let library = fmu_binary()?;
    models::ALL.iter().map(|m| seatcomfort::package::export(m, &library, &repository().join("fmu"), out)).collect()
}

fn model_description(write: bool) -> Result<(), String> {
    for m in models::ALL {
        let xml = (m.model_description)();
        if write {
            let path = repository().join("modelDescription").join(format!("{}.xml", (m.info)().model_identifier));
            std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
            println!("wrote {}", path.display());
        } else {
            print!("{xml}");
        }
    }
    Ok(())
}

/// Export, then shake the analytical occupant on both seats through the FMU's C ABI.
fn demo() -> Result<(), String> {
    for path in export(&repository().join("fmu"))? {
        println!("exported {}", path.display());
    }
    let fmu = Fmu::load(&repository().join("fmu/HumanSeatVibration.fmu"))?;
    let (input, output) = (fmu.value_reference("floor.acc_z")?, fmu.value_reference("pelvis.acc_z")?);
    println!("\nseat-to-pelvis transmissibility |H(f)|: FMU (sine 1 m/s2, 1 ms steps, 15 s settling) vs thesis 3.5 formula");
    println!("{:>6} {:>12} {:>12} {:>9} {:>12} {:>12} {:>9}", "f [Hz]", "rigid FMU", "thesis", "err [%]", "car FMU", "thesis", "err [%]");
    let thesis = Parameters::default();
    for f in [0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0] {
        let mut row = format!("{f:>6.1}");
        for (seat_type, seat) in [(1.0, Seat::Rigid), (2.0, Seat::StandardCarSeat)] {
            let instance = fmu.instantiate("demo")?;
            instance.initialize(0.0, &[("seat.type", seat_type)])?;
            let test = SineTest { f_hz: f, amplitude: 1.0, step_s: 1e-3, settle_s: 15.0, measure_periods: 5.0 };
            let ratio = test.amplitude_ratio(&instance, input, output)?;
            let expected = thesis.transmissibility(seat, f).norm();
            row += &format!(" {ratio:>12.5} {expected:>12.5} {:>9.4}", 100.0 * (ratio / expected - 1.0));
        }
        println!("{row}");
    }
    Ok(())
}

/// Export, then drive the vibration FMU with the reference sweep on both seats;
/// write the records, the seat-to-pelvis FRFs and a plot into `out`.
/// Thesis targets the shaker command compares with (thesis-targets.json
/// `vibration_experiment_ch3.resonances_hz`, `spinal_loads_ch4`), checked
/// against the file by `tests/harness.rs`.
pub struct SeatTargets {
    pub name: &'static str,
    pub seat_type: f64,
    /// (transmissibility, volunteer peak frequency used for the §7.3 score, MADYMO score)
    pub peaks: [(&'static str, f64, f64); 3],
    pub l3l4_compression_n: f64,
    pub l3l4_shear_n: f64,
}

const SEATS: [SeatTargets; 2] = [
    SeatTargets { name: "rigid", seat_type: 1.0, peaks: [("pelvis", 7.5, 98.0), ("T1", 7.0, 94.0), ("head", 5.0, 13.0)], l3l4_compression_n: 581.0, l3l4_shear_n: 95.0 },
    SeatTargets { name: "standard", seat_type: 2.0, peaks: [("pelvis", 3.5, 99.0), ("T1", 3.25, 95.0), ("head", 3.5, 99.0)], l3l4_compression_n: 852.0, l3l4_shear_n: 147.0 },
];

/// The thesis's shaker experiment (§3.2, Ch. 4) on the multibody occupant
/// through the packaged FMU: transmissibilities, their peaks and §7.3
/// frequency scores, and the L3-L4 loads, next to the thesis's numbers.
fn shaker(out: &Path) -> Result<(), String> {
    export(&repository().join("fmu"))?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let fmu = Fmu::load(&repository().join("fmu/HumanSeatVibration.fmu"))?;
    let sweep = Sweep::thesis();
    let signal = |t| sweep.acceleration(t);
    println!("sweep {:.1}-{:.0} Hz in {} s, rms 2.35 m/s2, peak 0.4 g, stroke ±{:.1} mm (corner {:.2} Hz)", sweep.f_start_hz, sweep.f_end_hz, sweep.duration_s, 1e3 * sweep.stroke_m, sweep.corner_frequency_hz());
    let outputs = ["pelvis.acc_z", "T1.acc_z", "head.acc_z", "spine.L3L4.force_z", "spine.L3L4.force_x"];
    let pairs = [(FLOOR_ACCELERATION, "pelvis.acc_z"), (FLOOR_ACCELERATION, "T1.acc_z"), (FLOOR_ACCELERATION, "head.acc_z"), ("pelvis.acc_z", "T1.acc_z"), ("pelvis.acc_z", "head.acc_z")];
    let labels = ["seat_to_pelvis", "seat_to_T1", "seat_to_head", "pelvis_to_T1", "pelvis_to_head"];
    let mut plot = Plot::new("Multibody occupant: seat-to-human transmissibility, reference sweep", "frequency [Hz]", "|H| [-]");
    plot.x_range = Some((0.0, 15.0));
    plot.bands.push(Band { label: "linear domain".into(), from: LINEAR_DOMAIN_HZ.0, to: LINEAR_DOMAIN_HZ.1 });
    for seat in &SEATS {
        let instance = fmu.instantiate("shaker")?;
        instance.initialize(0.0, &[("occupant.model", 2.0), ("seat.type", seat.seat_type)])?;
        let started = Instant::now();
        let series = ShakerTest::new(&signal, sweep.duration_s, &outputs).run(&instance)?;
        let elapsed = started.elapsed().as_secs_f64();
        write(&out.join(format!("record_multibody_{}.csv", seat.name)), &|w| csv::write_time_series(w, &series))?;
        let responses = frequency_responses(&series, &pairs, 4000, Overlap::ThreeQuarters)?;
        write(&out.join(format!("frf_multibody_{}.csv", seat.name)), &|w| csv::write_frequency_responses(w, &labels, &responses))?;
        println!("\n{} seat ({:.2} s for the {} s sweep, {:.0}x real time)", seat.name, elapsed, sweep.duration_s, sweep.duration_s / elapsed);
        println!("{:>16} {:>10} {:>8} {:>11} {:>11} {:>9}", "FRF", "peak [Hz]", "|H|", "volunteers", "score [%]", "MADYMO");
        for (k, (label, frf)) in labels.iter().zip(&responses).enumerate() {
            let (f, magnitude) = linear_domain(frf);
            let Some(peak) = largest_peak(&f, &magnitude, LINEAR_DOMAIN_HZ) else { continue };
            let minima: Vec<String> = extrema(&f, &magnitude, LINEAR_DOMAIN_HZ, 0.1 * peak.value).iter().filter(|e| e.kind == Kind::Minimum).map(|e| format!("{:.2}", e.frequency_hz)).collect();
            let target = seat.peaks.get(k).filter(|_| k < 3);
            let (volunteers, score, madymo) = match target {
                Some((_, f_test, madymo)) => (format!("{f_test:.2}"), format!("{:.0}", frequency_score(*f_test, peak.frequency_hz, LINEAR_DOMAIN_HZ.1 - LINEAR_DOMAIN_HZ.0)), format!("{madymo:.0}")),
                None => ("-".into(), "-".into(), "-".into()),
            };
            println!("{label:>16} {:>10.2} {:>8.3} {volunteers:>11} {score:>11} {madymo:>9}   minima {}", peak.frequency_hz, peak.value, minima.join(", "));
            if k < 3 {
                plot.curves.push(Curve { label: format!("{} {label}", seat.name), x: f, y: magnitude, dashed: seat.seat_type == 2.0 });
            }
        }
        let compression = -series.column("spine.L3L4.force_z")?.iter().fold(f64::INFINITY, |m, v| m.min(*v));
        let shear = series.column("spine.L3L4.force_x")?;
        let (anterior, posterior) = (shear.iter().fold(0.0f64, |m, v| m.max(*v)), -shear.iter().fold(0.0f64, |m, v| m.min(*v)));
        println!("L3-L4 peak compression {compression:.0} N (thesis {:.0} N, {:+.0} %); peak shear anterior {anterior:.0} N, posterior {posterior:.0} N (thesis {:.0} N)",
            seat.l3l4_compression_n, 100.0 * (compression / seat.l3l4_compression_n - 1.0), seat.l3l4_shear_n);
    }
    let svg = out.join("transmissibility_multibody.svg");
    std::fs::write(&svg, plot.to_svg()).map_err(|e| format!("{}: {e}", svg.display()))?;
    println!("\nwrote {}", out.display());
    Ok(())
}

/// Frequencies and |H| of `frf` inside the thesis's linear domain.
fn linear_domain(frf: &FrequencyResponse) -> (Vec<f64>, Vec<f64>) {
    (0..frf.frequency_hz.len())
        .filter(|k| frf.frequency_hz[*k] >= LINEAR_DOMAIN_HZ.0 - 0.5 && frf.frequency_hz[*k] <= LINEAR_DOMAIN_HZ.1 + 0.5)
        .map(|k| (frf.frequency_hz[k], frf.h[k].norm()))
        .unzip()
}

/// Create `path` and fill it with `content`.
fn write(path: &Path, content: &dyn Fn(&mut dyn std::io::Write) -> std::io::Result<()>) -> Result<(), String> {
    let mut file = std::io::BufWriter::new(std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?);
    content(&mut file).and_then(|_| std::io::Write::flush(&mut file)).map_err(|e| format!("{}: {e}", path.display()))
}

/// Median wall time of one 1 ms fmi2DoStep, over batches of steps.
fn bench(steps: usize) -> Result<(), String> {
    let fmu = Fmu::load(&repository().join("fmu/HumanSeatVibration.fmu"))?;
    let input = fmu.value_reference("floor.acc_z")?;
    let instance = fmu.instantiate("bench")?;
    instance.initialize(0.0, &[])?;
    let batch = 1000;
    let mut per_step_ns = Vec::new();
    let mut t = 0.0;
    for b in 0..steps.div_ceil(batch) {
        let start = Instant::now();
        for k in 0..batch {
            let a = (b * batch + k) as f64 * 1e-3;
            instance.set_real(&[input], &[a.sin()]).map_err(|s| format!("{s:?}"))?;
            instance.do_step(t, 1e-3).map_err(|s| format!("{s:?}"))?;
            t += 1e-3;
        }
        per_step_ns.push(start.elapsed().as_nanos() as f64 / batch as f64);
    }
    per_step_ns.sort_by(f64::total_cmp);
    let median = per_step_ns[per_step_ns.len() / 2];
    println!("HumanSeatVibration fmi2SetReal + fmi2DoStep(h = 1 ms): median {median:.0} ns per step over {} batches of {batch}", per_step_ns.len());
    println!("  min {:.0} ns, max {:.0} ns; real-time factor at the median: {:.0}x", per_step_ns[0], per_step_ns[per_step_ns.len() - 1], 1e-3 / (median * 1e-9));
    Ok(())
}

fn option<'a>(args: &'a [String], name: &str) -> Option<&'a str> {
    args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).map(String::as_str)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("export") => {
            let out = option(&args, "--out").map_or_else(|| repository().join("fmu"), PathBuf::from);
            export(&out).map(|paths| paths.iter().for_each(|p| println!("exported {}", p.display())))
        }
        Some("model-description") => model_description(args.iter().any(|a| a == "--write")),
        Some("demo") => demo(),
        Some("shaker") => shaker(&option(&args, "--out").map_or_else(|| repository().join("shaker"), PathBuf::from)),
        Some("bench") => match option(&args, "--steps").map_or(Ok(200_000), str::parse) {
            Ok(steps) => bench(steps),
            Err(e) => Err(format!("--steps: {e}")),
        },
        _ => Err(USAGE.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("{message}");
            ExitCode::FAILURE
        }
    }
}
