//! `seatcomfort` command line: export the FMUs, regenerate the committed model
//! descriptions, run the default simulation and the benchmarks.

use seatcomfort::analysis::frf::Overlap;
use seatcomfort::analysis::peaks::largest_peak;
use seatcomfort::analysis::plot::{Band, Curve, Plot};
use seatcomfort::analysis::shaker::{frequency_responses, seat_input};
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
  shaker [--out DIR]          export, then the thesis 3.2 sweep on both seats: CSV tables and an SVG of |H| in DIR (default: shaker/)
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
fn shaker(out: &Path) -> Result<(), String> {
    export(&repository().join("fmu"))?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let fmu = Fmu::load(&repository().join("fmu/HumanSeatVibration.fmu"))?;
    let sweep = Sweep::thesis();
    let signal = |t| sweep.acceleration(t);
    println!("sweep {:.1}-{:.0} Hz in {} s, stroke ±{:.1} mm (corner {:.2} Hz)", sweep.f_start_hz, sweep.f_end_hz, sweep.duration_s, 1e3 * sweep.stroke_m, sweep.corner_frequency_hz());
    let mut plot = Plot::new("Seat-to-pelvis transmissibility, reference sweep", "frequency [Hz]", "|H| [-]");
    plot.x_range = Some((0.0, 15.0));
    // Volunteer resonance ranges of thesis §3.4 (targets JSON resonances_hz).
    plot.bands.push(Band { label: "rigid: volunteers".into(), from: 4.5, to: 9.0 });
    plot.bands.push(Band { label: "car seat: volunteers".into(), from: 3.5, to: 8.0 });
    let mut responses: Vec<FrequencyResponse> = Vec::new();
    for (seat_type, seat, name) in [(1.0, Seat::Rigid, "rigid"), (2.0, Seat::StandardCarSeat, "standard")] {
        let instance = fmu.instantiate("shaker")?;
        instance.initialize(0.0, &[("seat.type", seat_type)])?;
        let series = ShakerTest::new(&signal, sweep.duration_s, &["pelvis.acc_z"]).run(&instance)?;
        write(&out.join(format!("record_{name}.csv")), &|w| csv::write_time_series(w, &series))?;
        // 20 s segments at 75 % overlap tile the 60 s record (see analysis::frf).
        let frf = frequency_responses(&series, &[(seat_input(&fmu), "pelvis.acc_z")], 4000, Overlap::ThreeQuarters)?.remove(0);
        let band: Vec<usize> = (0..frf.frequency_hz.len()).filter(|k| frf.frequency_hz[*k] <= 15.0).collect();
        let f: Vec<f64> = band.iter().map(|k| frf.frequency_hz[*k]).collect();
        let exact: Vec<f64> = f.iter().map(|f| Parameters::default().transmissibility(seat, *f).norm()).collect();
        let magnitude: Vec<f64> = band.iter().map(|k| frf.h[*k].norm()).collect();
        if let (Some(p), Some(e)) = (largest_peak(&f, &magnitude, (0.5, 15.0)), largest_peak(&f, &exact, (0.5, 15.0))) {
            println!("{name:>8}: FMU peak {:.3} Hz |H| {:.3}; thesis 3.5 formula {:.3} Hz |H| {:.3}", p.frequency_hz, p.value, e.frequency_hz, e.value);
        }
        plot.curves.push(Curve { label: format!("{name}: FMU H1"), x: f.clone(), y: magnitude, dashed: false });
        plot.curves.push(Curve { label: format!("{name}: thesis 3.5"), x: f, y: exact, dashed: true });
        responses.push(frf);
    }
    write(&out.join("frf_seat_to_pelvis.csv"), &|w| csv::write_frequency_responses(w, &["rigid", "standard"], &responses))?;
    let svg = out.join("seat_to_pelvis.svg");
    std::fs::write(&svg, plot.to_svg()).map_err(|e| format!("{}: {e}", svg.display()))?;
    println!("wrote {}", out.display());
    Ok(())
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
