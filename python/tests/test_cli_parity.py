"""The package's results equal the CLI's byte for byte: modal JSON, campbell/unbalance CSV,
static and quasistatic JSON, a run's channels.npy, a sweep's sweep.csv."""

import numpy as np

import raceway

RIGID = "rotor-table2-rigid.toml"


def test_modal_json_equals_cli(cli, scenes):
    s = raceway.load(scenes / RIGID)
    m = s.modal(speed="5400 rpm", modes=6)
    out = cli("modal", scenes / RIGID, "--speed", "5400 rpm", "--modes", "6", "--json").stdout
    assert out == m.json_text + "\n"
    assert m.frequencies_hz.shape == (6,) and m.shapes.shape == (6, len(m.nodes), 5)
    # regression values of this scene (rotor on linear bearings, 5400 rpm)
    assert abs(m.frequencies_hz[0] - 447.3) < 1.0


def test_modal_with_overrides_equals_cli(cli, scenes):
    s = raceway.load(scenes / RIGID, set={"rotor.disks.0.width": "80 mm"})
    s.set("rotor.damping.stiffness_proportional", "2e-6 s")
    m = s.modal(speed=3000, lateral=True)
    out = cli("modal", scenes / RIGID, "--speed", "3000.0 rpm", "--lateral", "--json", "--set", "rotor.disks.0.width=80 mm", "--set", "rotor.damping.stiffness_proportional=2e-6 s").stdout
    assert out == m.json_text + "\n"


def test_campbell_unbalance_static_equal_cli(cli, scenes, tmp_path):
    s = raceway.load(scenes / RIGID)
    c = s.campbell("0:6000:1500rpm", modes=4)
    cli("campbell", scenes / RIGID, "--speeds", "0:6000:1500rpm", "--modes", "4", "--out", tmp_path / "c")
    assert (tmp_path / "c" / "campbell.csv").read_text() == c.csv
    assert (tmp_path / "c" / "criticals.json").read_text() == c.criticals_text
    assert c.frequencies_hz.shape == (5, 4)
    u = s.unbalance("1000:5000:1000rpm", node="rotor.n5")
    cli("unbalance", scenes / RIGID, "--speeds", "1000:5000:1000rpm", "--node", "rotor.n5", "--out", tmp_path / "u")
    assert (tmp_path / "u" / "response.csv").read_text() == u.csv
    assert u.u_y.dtype == complex and u.u_y.shape == (5,)
    st = s.static()
    assert cli("static", scenes / RIGID, "--json").stdout == st.json_text + "\n"


def test_quasistatic_equals_cli(cli, scenes):
    q = raceway.load(scenes / "bearing-table2-left.toml").quasistatic()
    assert cli("quasistatic", scenes / "bearing-table2-left.toml", "--json").stdout == q.json_text + "\n"
    balls = q.balls(q.bearings[0]["name"])
    assert balls["load_inner_n"].ndim == 1 and len(balls["load_inner_n"]) > 0


def test_run_channels_equal_cli(cli, scenes, tmp_path):
    scene = scenes / "quickstart-jeffcott.toml"
    r = raceway.load(scene).run(duration="0.05 s", out=tmp_path / "py", progress=False)
    cli("run", scene, "--duration", "0.05 s", "--out", tmp_path / "cli", "-q", "--no-report")
    assert (tmp_path / "py" / "channels.npy").read_bytes() == (tmp_path / "cli" / "channels.npy").read_bytes()
    assert (tmp_path / "py" / "index.json").read_bytes() == (tmp_path / "cli" / "index.json").read_bytes()
    # the CLI writes metrics.json beside summary.json, the same as the package
    cli_metrics = raceway.open_run(tmp_path / "cli").metrics
    assert cli_metrics == r.metrics
    assert r.status == "completed" and r.time[-1] == 0.05
    name = r.channels.names[1]
    assert np.array_equal(r.channels[name], np.load(tmp_path / "cli" / "channels.npy")[:, 2])
    m = r.metrics["channels"][name]
    x = r.channels[name]
    total = 0.0
    for v in x.tolist():  # summed in order, as the library sums
        total += v
    assert m["mean"] == total / len(x)
    assert m["amplitude"] == 0.5 * (x.max() - x.min())


def test_sweep_csv_equals_cli(cli, scenes, tmp_path):
    scene = scenes / "quickstart-jeffcott.toml"
    s = raceway.load(scene)
    res = raceway.sweep(s, speeds="2000:4000:1000rpm", vary={"disk.mass": ["2 kg", "3 kg"]}, jobs=2, duration="0.1 s", settle="0.05 s", out=tmp_path / "py", progress=False)
    cli("sweep", scene, "--speeds", "2000:4000:1000rpm", "--vary", "disk.mass=2 kg,3 kg", "--jobs", "2", "--duration", "0.1 s", "--settle", "0.05 s", "--out", tmp_path / "cli", "-q", "--no-report")
    assert (tmp_path / "cli" / "sweep.csv").read_text() == res.csv
    assert (tmp_path / "cli" / "waterfall.npy").read_bytes() == (tmp_path / "py" / "waterfall.npy").read_bytes()
    assert res.waterfall.shape[0] == 6 and not res.failed
    assert res.case(0).status == "completed"
