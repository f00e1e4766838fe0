//! Reliability of a run's folder (issue 12), through the `raceway` binary as a user or a
//! scheduler meets it: kill -9 at several points (one in the middle of a checkpoint write) and
//! `raceway resume` give the bytes of an uninterrupted run; SIGTERM stops with status
//! `interrupted` and exit 3; a second writer is refused; a killed run never leaves an earlier
//! run's summary beside its records; a full disk leaves loadable records and exit 2; a killed
//! sweep resumes and computes only the cases it had not finished; caps turn resource-eating
//! scene values into errors.
//!
//! The kill test runs 40 ms of `scenes/paper-table2-asymmetric.toml` (the 0.2 s run is
//! the same test with `RACEWAY_KILL_TEST_DURATION="0.2 s"`, about four minutes here; VALIDATION.md
//! "Reliability").

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

fn raceway() -> Command {
    Command::new(env!("CARGO_BIN_EXE_raceway"))
}

fn scene(name: &str) -> String {
    format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

fn run_cmd(scene_file: &str, out: &Path, extra: &[&str]) -> Command {
    let mut c = raceway();
    c.args(["run", scene_file, "-q", "--no-report", "--out"]).arg(out).args(extra);
    c
}

fn resume(dir: &Path) -> Output {
    raceway().args(["resume", "-q", "--no-report"]).arg(dir).output().unwrap()
}

/// Wait until `dir` holds a run that has started integrating (its summary says running and
/// its records exist), or the child has ended.
fn wait_started(child: &mut Child, dir: &Path) {
    let t0 = Instant::now();
    while t0.elapsed() < Duration::from_secs(60) {
        if child.try_wait().unwrap().is_some() {
            return;
        }
        let running = std::fs::read_to_string(dir.join("summary.json"))
            .is_ok_and(|s| s.contains("\"status\": \"running\""));
        if running && dir.join("channels.npy").exists() {
            return;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    panic!("the run in {} did not start", dir.display());
}

fn signal(child: &Child, sig: libc::c_int) {
    // SAFETY: sending a signal to our own child process.
    unsafe {
        libc::kill(child.id() as libc::pid_t, sig);
    }
}

fn npy(dir: &Path) -> Vec<u8> {
    std::fs::read(dir.join("channels.npy")).unwrap()
}

/// Rows in the NPY header, and whole rows in the file.
fn npy_rows(dir: &Path, cols: usize) -> (usize, usize) {
    let (rows, c, _) = raceway_core::record::read_npy(&dir.join("channels.npy")).unwrap();
    assert_eq!(c, cols);
    let len = std::fs::metadata(dir.join("channels.npy")).unwrap().len() as usize;
    (rows, (len - 128) / (8 * cols))
}

#[test]
fn kill_minus_nine_then_resume_gives_the_uninterrupted_bytes() {
    let duration = std::env::var("RACEWAY_KILL_TEST_DURATION").unwrap_or_else(|_| "40 ms".into());
    let s = scene("paper-table2-asymmetric.toml");
    let tmp = tempfile::tempdir().unwrap();
    let d = |n: &str| tmp.path().join(n);
    let args = ["--duration", duration.as_str(), "--set", "output.checkpoint=\"150 ms\""];
    let t0 = Instant::now();
    let o = run_cmd(&s, &d("reference"), &args).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let wall = t0.elapsed().as_secs_f64();
    let reference = npy(&d("reference"));

    // kill points at fixed fractions of the simulated time (read from the checkpoints the run
    // reports in its summary), each a little after a checkpoint so that the resumed run redoes
    // steps; the last one kills the resumed run again before resuming a second time
    let t_end = raceway_core::units::Time::parse(&duration).unwrap().value();
    for (k, fraction) in [0.3, 0.65, 0.5].into_iter().enumerate() {
        let dir = d(&format!("kill{k}"));
        let mut child = run_cmd(&s, &dir, &args).spawn().unwrap();
        wait_started(&mut child, &dir);
        while child.try_wait().unwrap().is_none()
            && summary(&dir)["checkpoint_t"].as_f64().unwrap_or(0.0) < fraction * t_end
        {
            std::thread::sleep(Duration::from_millis(2));
        }
        std::thread::sleep(Duration::from_secs_f64(wall * 0.05));
        child.kill().unwrap(); // SIGKILL
        let status = child.wait().unwrap();
        let st = summary(&dir);
        let killed_at = st["checkpoint_t"].clone();
        if status.success() {
            eprintln!("kill point {k}: the run finished before the kill");
        } else {
            assert_eq!(st["status"], "running", "a killed run's summary says it was running");
        }
        if k == 2 {
            let mut again = raceway()
                .args(["resume", "-q", "--no-report"])
                .arg(&dir)
                .stderr(Stdio::null())
                .spawn()
                .unwrap();
            std::thread::sleep(Duration::from_secs_f64(wall * 0.2));
            again.kill().unwrap();
            again.wait().unwrap();
        }
        let o = resume(&dir);
        assert!(o.status.success(), "kill point {k}: {}", stderr(&o));
        assert!(
            npy(&dir) == reference,
            "kill point {k} (checkpoint at t = {}): the resumed records differ",
            st["checkpoint_t"]
        );
        let st = summary(&dir);
        assert_eq!(st["status"], "completed");
        assert!(st["resumes"].as_u64().unwrap() >= 1);
        assert!(!dir.join("checkpoint.bin").exists(), "a completed run keeps no checkpoint");
        eprintln!("kill point {k}: killed after the checkpoint at t = {killed_at} s; resumed: identical");
    }

    // killed in the middle of writing its third checkpoint: the second one stays good
    let dir = d("abort-in-checkpoint");
    let o = run_cmd(&s, &dir, &["--duration", duration.as_str(), "--set", "output.checkpoint=\"20 ms\""])
        .env("RACEWAY_FAULT_ABORT_IN_CHECKPOINT", "3")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), None, "the process aborts: {}", stderr(&o));
    let partial: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with(".checkpoint.bin."))
        .collect();
    assert_eq!(partial.len(), 1, "the cut-short checkpoint is left as a temporary file");
    assert!(dir.join("checkpoint.bin").exists());
    let o = raceway().args(["resume", "-q", "--no-report"]).arg(&dir).args([] as [&str; 0]).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(npy(&dir) == reference, "resumed from the checkpoint before the one cut short");
    assert!(
        std::fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .all(|e| !e.file_name().to_string_lossy().ends_with(".tmp"))
    );
}

#[test]
fn sigterm_interrupts_resumably_and_a_second_writer_is_refused() {
    let s = scene("quickstart-jeffcott.toml");
    let tmp = tempfile::tempdir().unwrap();
    let d = |n: &str| tmp.path().join(n);
    let args = ["--duration", "40 s"];
    let o = run_cmd(&s, &d("reference"), &args).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));

    let dir = d("term");
    let mut child = run_cmd(&s, &dir, &args).stderr(Stdio::piped()).spawn().unwrap();
    wait_started(&mut child, &dir);
    // a second run into the same folder is refused, naming the holder; nothing of the first is lost
    let second = run_cmd(&s, &dir, &["--duration", "20 s", "--set", "disk.mass=\"2 kg\""]).output().unwrap();
    let e = stderr(&second);
    assert_eq!(second.status.code(), Some(1), "{e}");
    assert!(e.contains("in use by another raceway run") && e.contains(&format!("pid {}", child.id())), "{e}");
    signal(&child, libc::SIGTERM);
    let o = child.wait_with_output().unwrap();
    if o.status.success() {
        eprintln!("the run finished before SIGTERM arrived; nothing to interrupt");
        return;
    }
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(3), "{e}");
    assert!(e.contains("interrupted at t =") && e.contains("raceway resume"), "{e}");
    let st = summary(&dir);
    assert_eq!(st["status"], "interrupted");
    assert_eq!(st["resumable"], true);
    assert!(dir.join("checkpoint.bin").exists());
    let (header, whole) = npy_rows(&dir, 6);
    assert_eq!(header, whole, "an interrupted run's header counts its rows");
    assert_eq!(st["samples"].as_u64().unwrap() as usize, header);
    let o = resume(&dir);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(npy(&dir) == npy(&d("reference")), "resumed after SIGTERM: identical records");
    // resuming a completed run changes nothing
    let o = resume(&dir);
    assert!(o.status.success() && npy(&dir) == npy(&d("reference")));
}

#[test]
fn a_killed_run_never_leaves_an_earlier_summary_beside_its_records() {
    let s = scene("quickstart-jeffcott.toml");
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("reused");
    let o = run_cmd(&s, &dir, &["--duration", "0.2 s"]).output().unwrap();
    assert!(o.status.success());
    std::fs::write(dir.join("report.html"), "an old report").unwrap();
    std::fs::write(dir.join("notes.txt"), "the user's").unwrap();
    let mut child =
        run_cmd(&s, &dir, &["--duration", "40 s", "--set", "disk.mass=\"2 kg\""]).spawn().unwrap();
    wait_started(&mut child, &dir);
    child.kill().unwrap();
    child.wait().unwrap();
    let st = summary(&dir);
    assert_eq!(st["status"], "running", "the summary is the killed run's, not the earlier completed one's");
    assert_eq!(st["scene"]["component"][0]["mass"], "2 kg", "{}", st["scene"]);
    assert!(!dir.join("report.html").exists(), "the earlier run's report is gone");
    assert!(dir.join("notes.txt").exists(), "files that are not a run's outputs are left alone");
    let scene_toml = std::fs::read_to_string(dir.join("scene.toml")).unwrap();
    assert!(scene_toml.contains("2 kg") && scene_toml.contains("40 s"), "{scene_toml}");
}

#[test]
fn a_full_disk_leaves_loadable_records_exit_2_and_a_resumable_run() {
    let s = scene("quickstart-jeffcott.toml");
    let tmp = tempfile::tempdir().unwrap();
    let d = |n: &str| tmp.path().join(n);
    let o = run_cmd(&s, &d("reference"), &["--duration", "20 s"]).output().unwrap();
    assert!(o.status.success());

    // the disk fills part-way through a row (write-failure injection: 200000 bytes of rows)
    let dir = d("full");
    let o = run_cmd(&s, &dir, &["--duration", "20 s"])
        .env("RACEWAY_FAULT_WRITE_BYTES", "200000")
        .output()
        .unwrap();
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("the disk is full") && e.contains("channels.npy") && e.contains("more"), "{e}");
    let (header, whole) = npy_rows(&dir, 6);
    assert_eq!(
        (header, whole),
        (200_000 / 48, 200_000 / 48),
        "the file is cut to its whole rows and says so"
    );
    let index: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("index.json")).unwrap()).unwrap();
    assert_eq!(index["rows"], header);
    let st = summary(&dir);
    assert_eq!((st["status"].as_str(), st["resumable"].as_bool()), (Some("failed"), Some(true)));
    assert_eq!(st["samples"], header);
    assert!(reference_prefix(&npy(&d("reference")), &npy(&dir), header * 48));
    // with room again, the run resumes and completes
    let o = resume(&dir);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(npy(&dir) == npy(&d("reference")));

    // a disk too small before the run starts: refused at once, no empty files left
    let mnt = d("tmpfs");
    std::fs::create_dir_all(&mnt).unwrap();
    let mounted = Command::new("mount").args(["-t", "tmpfs", "-o", "size=2m", "tmpfs"]).arg(&mnt).output();
    match mounted {
        Ok(m) if m.status.success() => {
            let dir = mnt.join("run");
            let o = run_cmd(&s, &dir, &["--duration", "20 s"]).output().unwrap();
            let e = stderr(&o);
            let _ = Command::new("umount").arg(&mnt).status();
            assert_eq!(o.status.code(), Some(2), "{e}");
            assert!(e.contains("not enough disk") && e.contains("are free"), "{e}");
        }
        other => eprintln!(
            "no 2 MB tmpfs on this machine ({}); the full disk was tested by write-failure injection only",
            other.map_or_else(|e| e.to_string(), |m| stderr(&m).trim().to_string())
        ),
    }
}

/// Whether the first `bytes` bytes of rows of `b` are those of `a`.
fn reference_prefix(a: &[u8], b: &[u8], bytes: usize) -> bool {
    a.len() >= 128 + bytes && b.len() == 128 + bytes && a[128..128 + bytes] == b[128..]
}

fn sweep_cmd(out: &Path, extra: &[&str]) -> Command {
    let mut c = raceway();
    c.args([
        "sweep",
        &scene("quickstart-jeffcott.toml"),
        "--speeds",
        "2000:7000:1000rpm",
        "--duration",
        "15 s",
    ])
    .args(["--settle", "1 s", "--channels", "disk.position.y", "--no-report", "--jobs", "1", "--out"])
    .arg(out)
    .args(extra);
    c
}

fn modified(p: &Path) -> std::time::SystemTime {
    std::fs::metadata(p).unwrap().modified().unwrap()
}

#[test]
fn an_interrupted_sweep_resumes_and_computes_only_the_rest() {
    let tmp = tempfile::tempdir().unwrap();
    let d = |n: &str| tmp.path().join(n);
    let o = sweep_cmd(&d("whole"), &[]).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));

    let out = d("cut");
    let mut child = sweep_cmd(&out, &[]).stderr(Stdio::piped()).spawn().unwrap();
    let mut err = child.stderr.take().unwrap();
    // one line per finished case: stop after the second
    let mut text = String::new();
    let mut buf = [0u8; 256];
    while text.matches("] case ").count() < 2 {
        let n = std::io::Read::read(&mut err, &mut buf).unwrap();
        assert!(n > 0, "the sweep ended early: {text}");
        text.push_str(&String::from_utf8_lossy(&buf[..n]));
    }
    signal(&child, libc::SIGTERM);
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut err, &mut rest).unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(3), "{text}{rest}");
    assert!(rest.contains("interrupted:") && rest.contains("--resume"), "{rest}");
    assert!(!out.join("sweep.csv").exists(), "an interrupted sweep writes no table");
    let cases: Vec<PathBuf> = {
        let mut v: Vec<PathBuf> =
            std::fs::read_dir(out.join("cases")).unwrap().flatten().map(|e| e.path()).collect();
        v.sort();
        v
    };
    let done: Vec<(PathBuf, std::time::SystemTime)> = cases
        .iter()
        .filter(|c| summary(c)["status"] == "completed")
        .map(|c| (c.clone(), modified(&c.join("channels.npy"))))
        .collect();
    assert!(done.len() >= 2, "{done:?}");

    let o = sweep_cmd(&out, &["--resume"]).output().unwrap();
    let e = stderr(&o);
    assert!(o.status.success(), "{e}");
    let counted = |what: &str| -> usize {
        let at = e.find(what).unwrap_or_else(|| panic!("{what:?} in {e}"));
        e[..at].rsplit(|c: char| !c.is_ascii_digit()).next().unwrap().parse().unwrap()
    };
    let (kept, resumed, started) =
        (counted(" cases kept"), counted(" continued from"), counted(" run from the start"));
    assert_eq!(kept, done.len(), "{e}");
    assert_eq!(kept + resumed + started, 6, "{e}");
    for (c, t) in &done {
        assert_eq!(
            modified(&c.join("channels.npy")),
            *t,
            "{}: a completed case is not computed again",
            c.display()
        );
    }
    assert!(
        std::fs::read(out.join("sweep.csv")).unwrap() == std::fs::read(d("whole").join("sweep.csv")).unwrap()
    );
    eprintln!("resumed sweep: {kept} kept, {resumed} resumed, {started} started");

    // another plan in the same folder is refused
    let o = sweep_cmd(&out, &["--resume", "--set", "disk.mass=\"2 kg\""]).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("holds another sweep"), "{}", stderr(&o));
}

#[test]
fn a_killed_shard_is_named_by_merge_and_finishes_with_resume() {
    let tmp = tempfile::tempdir().unwrap();
    let d = |n: &str| tmp.path().join(n);
    let shard = |k: &str, extra: &[&str]| {
        sweep_cmd(&d(&format!("s{k}")), &[&["--shard", &format!("{k}/2")], extra].concat())
    };
    assert!(shard("1", &[]).output().unwrap().status.success());
    let mut child = shard("2", &[]).spawn().unwrap();
    let t0 = Instant::now();
    while !d("s2/shard.json").exists() && t0.elapsed() < Duration::from_secs(30) {
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let shard_json = std::fs::read_to_string(d("s2/shard.json")).unwrap();
    assert!(shard_json.contains("\"finished\": false"), "{shard_json}");
    let o = raceway().arg("merge").arg(d("m")).arg(d("s1")).arg(d("s2")).output().unwrap();
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("shard 2/2") && e.contains("did not finish") && e.contains("--resume"), "{e}");
    assert!(shard("2", &["--resume"]).output().unwrap().status.success());
    let o = raceway().arg("merge").arg(d("m")).arg(d("s1")).arg(d("s2")).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let whole = d("whole");
    assert!(sweep_cmd(&whole, &[]).output().unwrap().status.success());
    for f in ["sweep.csv", "sweep.json", "plan.json", "waterfall.npy"] {
        assert!(std::fs::read(d("m").join(f)).unwrap() == std::fs::read(whole.join(f)).unwrap(), "{f}");
    }
}

#[test]
fn caps_turn_resource_eating_values_into_errors() {
    let tmp = tempfile::tempdir().unwrap();
    let q = scene("quickstart-jeffcott.toml");
    // 1e12 samples: refused before anything is written
    let dir = tmp.path().join("rate");
    let o = run_cmd(&q, &dir, &["--set", "output.rate=\"1e12 Hz\""]).output().unwrap();
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("output.max_size") && e.contains("samples"), "{e}");
    assert!(!dir.join("channels.npy").exists());
    // a crawling run: more steps in one output interval than simulation.max_steps
    let dir = tmp.path().join("crawl");
    let o = run_cmd(&q, &dir, &["--set", "simulation.max_steps=50", "--set", "output.rate=\"2 Hz\""])
        .output()
        .unwrap();
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("more than 50 steps within one output interval")
            && e.contains("fastest-varying entries `"),
        "{e}"
    );
    assert_eq!(summary(&dir)["resumable"], false);
    // a shaft of a million elements: an error, not an abort on allocation
    let rotor = String::from(
        "[simulation]\nduration = \"1 ms\"\n[[component]]\ntype = \"shaft\"\nname = \"rotor\"\nmaterial = { youngs_modulus = \"211 GPa\", poisson_ratio = 0.3, density = \"7950 kg/m^3\" }\n\
         segments = [{ length = \"1 m\", outer_diameter = \"50 mm\", elements = 1000000 }]\n",
    );
    let f = tmp.path().join("huge.toml");
    std::fs::write(&f, rotor).unwrap();
    for cmd in ["info", "run"] {
        let mut c = raceway();
        c.arg(cmd).arg(&f);
        if cmd == "run" {
            c.arg("--out").arg(tmp.path().join("huge"));
        }
        let o = c.output().unwrap();
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{cmd}: {e}");
        assert!(e.contains("at most 500 elements"), "{cmd}: {e}");
    }
}

#[test]
fn exit_codes_are_documented_ones() {
    let q = scene("quickstart-jeffcott.toml");
    let tmp = tempfile::tempdir().unwrap();
    let code = |args: &[&str]| raceway().args(args).output().unwrap().status.code();
    assert_eq!(code(&["--help"]), Some(0));
    assert_eq!(code(&["run", "--help"]), Some(0));
    assert_eq!(code(&["--version"]), Some(0));
    assert_eq!(code(&["run", &q]), Some(1), "a usage error is 1 (2 is a failed run)");
    assert_eq!(code(&["no-such-command"]), Some(1));
    let out = tmp.path().join("neg").display().to_string();
    let o = raceway().args(["run", &q, "--out", &out, "--duration", "-1 s"]).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("must be positive"), "{}", stderr(&o));
    let o = raceway().args(["resume"]).arg(tmp.path()).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("holds no run"), "{}", stderr(&o));
}

#[test]
fn the_scene_toml_of_a_run_repeats_it_bit_for_bit() {
    let q = scene("quickstart-jeffcott.toml");
    let tmp = tempfile::tempdir().unwrap();
    let a = tmp.path().join("a");
    let o = run_cmd(&q, &a, &["--duration", "0.3 s", "--set", "disk.mass=\"1.7 kg\""]).output().unwrap();
    assert!(o.status.success());
    let st = summary(&a);
    assert_eq!(st["scene"]["simulation"]["duration"], "0.3 s", "the summary holds the scene that ran");
    let b = tmp.path().join("b");
    let o = run_cmd(&a.join("scene.toml").display().to_string(), &b, &[]).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(npy(&a) == npy(&b));
}
