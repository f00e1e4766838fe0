"""Scene construction, errors, results' save/load and plots, run folders."""

import json
import os
import signal
import threading

import numpy as np
import pytest

import raceway

RIGID = "rotor-table2-rigid.toml"


def test_from_toml_and_dict_equal_the_file(scenes):
    text = (scenes / RIGID).read_text()
    a = raceway.load(scenes / RIGID).modal(speed="2000 rpm")
    b = raceway.Scene.from_toml(text, dir=scenes).modal(speed="2000 rpm")
    c = raceway.Scene.from_dict(raceway.load(scenes / RIGID).table, dir=scenes).modal(speed="2000 rpm")
    assert a.json_text == b.json_text == c.json_text


def test_scene_error_names_file_line_key(scenes, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text((scenes / RIGID).read_text().replace('name = "rotor"', 'name = "rotor"\nmas = 3', 1))
    with pytest.raises(raceway.SceneError) as e:
        raceway.load(bad)
    assert e.value.file == str(bad) and e.value.key.endswith("mas") and e.value.line is not None
    assert str(e.value).startswith(f"{bad}:{e.value.line}: ")


def test_set_error_names_the_key_and_is_not_kept(scenes):
    s = raceway.load(scenes / RIGID)
    with pytest.raises(raceway.SceneError) as e:
        s.set("nosuch.key", 1)
    assert e.value.key == "nosuch.key" and e.value.from_override and e.value.line is None
    assert s.overrides == []
    with pytest.raises(raceway.SceneError) as e:
        s.set("simulation.rtol", "tight")
    assert e.value.key == "simulation.rtol"


def test_set_values_as_on_the_command_line(scenes):
    s = raceway.load(scenes / RIGID).set("simulation.rtol", 1e-9).set("simulation.duration", "0.2 s")
    assert s.table["simulation"]["rtol"] == 1e-9 and s.table["simulation"]["duration"] == "0.2 s"
    assert "rotor" in s.info()


def test_analysis_error_is_raceway_error(scenes):
    with pytest.raises(raceway.Error, match="free rigid bodies"):
        raceway.load(scenes / "quickstart-jeffcott.toml").modal()


def test_results_save_load_and_plot(scenes, tmp_path):
    s = raceway.load(scenes / RIGID)
    for r in [s.modal(speed="3000 rpm", modes=4), s.campbell("0:4000:2000rpm", modes=4), s.static(), raceway.load(scenes / "bearing-table2-left.toml").quasistatic()]:
        p = tmp_path / f"{r.kind}.json"
        r.save(p)
        back = raceway.Result.load(p)
        assert type(back) is type(r)
        assert json.dumps(back.to_dict(), sort_keys=True) == json.dumps(r.to_dict(), sort_keys=True)
        fig = r.plot()
        assert fig.axes and fig.axes[0].lines
    m = s.modal(speed="3000 rpm", modes=4)
    assert np.array_equal(raceway.Result.load(tmp_path / "modal.json").shapes, m.shapes)


def test_bearing_grouping_and_open_run(scenes, tmp_path):
    r = raceway.load(scenes / "bearing-axial-preload.toml").run(duration="1 ms", out=tmp_path / "b", progress=False)
    left = r.bearing("left")
    z = int(raceway.load(scenes / "bearing-axial-preload.toml").table["component"][1].get("balls", 0)) or left.balls.load_inner.shape[1]
    assert left.balls.load_inner.shape == (len(r.time), z)
    assert np.array_equal(left.balls.load_inner[:, 3], r.channels["left.inner_race.ball3.load"])
    assert "land.cage_speed" in left.channels
    again = raceway.open_run(tmp_path / "b")
    assert np.array_equal(again.data, r.data) and again.metrics == r.metrics
    assert again.metrics["cages"][0]["bearing"] == "left"


def test_ctrl_c_interrupts_cleanly(scenes, tmp_path):
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(raceway.RunInterrupted) as e:
        raceway.load(scenes / "bearing-axial-preload.toml").run(duration="10 s", out=tmp_path / "i", progress=False)
    timer.cancel()
    assert e.value.result.status == "interrupted"
    assert (tmp_path / "i" / "checkpoint.bin").exists()
    assert 0 < e.value.time < 10


def test_run_failed_carries_time_entry_and_results(scenes, tmp_path):
    s = raceway.load(scenes / "quickstart-jeffcott.toml").set("simulation.limits.length", "1 nm")
    with pytest.raises(raceway.RunFailed) as e:
        s.run(duration="0.05 s", out=tmp_path / "f", progress=False)
    assert e.value.state_entry is not None and e.value.time >= 0
    assert e.value.result.status == "failed"
