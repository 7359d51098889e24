"""memshell.run: the same files and numbers as `memshell run`, progress, Ctrl-C, and the
refusals and failures of a run."""
import gc
import json
import os
import signal
import sys
import tempfile
import threading

import pytest

import memshell
from conftest import cli, source

DEMO = source("cases", "demo.toml")


def read(path):
    with open(path) as f:
        return f.read()


def steps_of(summary):
    return summary["steps"]


def test_run_equals_the_command_line_bitwise(in_tmp):
    cli("run", DEMO, "--out", "cli", "--threads", "1", "--quiet", "--set", "material.kB=30")
    case = memshell.Case.load(DEMO)
    case.set("material.kB", 30)
    r = memshell.run(case, out="py", threads=1)
    assert r.status == "converged" and r.converged and r.out == "py"
    assert read("py/history.csv") == read("cli/history.csv")
    cli_summary = json.loads(read("cli/summary.json"))
    py_summary = json.loads(read("py/summary.json"))
    assert r.records == steps_of(py_summary) == steps_of(cli_summary)
    assert r.final == cli_summary["final"] and len(r.records) == 6
    assert py_summary["overrides"] == cli_summary["overrides"] == {"material.kB": "30"}
    assert sorted(os.listdir("py")) == sorted(os.listdir("cli"))


def test_without_out_the_files_live_as_long_as_the_result(in_tmp):
    r = memshell.run(DEMO, threads=1)  # a path is loaded as a case
    assert r.status == "converged" and r.out.startswith(tempfile.gettempdir())
    assert os.path.isfile(os.path.join(r.out, "summary.json"))
    assert os.listdir(in_tmp) == []
    assert r.final["measures"]["tip"] == pytest.approx(9.455, abs=1e-3)  # README's number
    assert r.summary["case"] == "demo" and r.critical_points == [] and r.reason == ""
    out = r.out
    del r
    gc.collect()
    assert not os.path.exists(out) and not os.path.exists(os.path.dirname(out))


def test_surface_of_a_step_is_its_vtp_file(in_tmp):
    r = memshell.run(DEMO, out="o", threads=1)
    last = r.surface()
    assert last.mesh.face_count > 0 and last.mesh.source.endswith("step_0005.vtp")
    assert set(last.fields) >= {"displacement", "H", "K", "normal"}
    assert last.fields["displacement"].shape == (last.mesh.vertex_count, 3)
    # The tip's deflection: the largest z displacement is the point force's measure.
    assert last.fields["displacement"][:, 2].max() == pytest.approx(r.final["measures"]["tip"],
                                                                     rel=1e-3)
    first = r.surface(0)
    assert abs(first.fields["displacement"]).max() < 1e-2
    r.write_vtp("copy.vtp", step=2)
    assert read("copy.vtp") == read("o/steps/step_0002.vtp")
    with pytest.raises(IndexError):
        r.surface(6)
    sparse = memshell.run(memshell.Case.load(DEMO, set=["output.every=2"]), threads=1)
    with pytest.raises(FileNotFoundError, match="step_0001.vtp"):
        sparse.surface(1)
    assert sparse.surface(2).mesh.vertex_count == first.mesh.vertex_count


def test_earlier_results_move_aside_unless_overwritten(in_tmp):
    memshell.run(DEMO, out="o", threads=1)
    memshell.run(DEMO, out="o", threads=1)
    assert os.path.isdir("o.old-1") and os.path.isfile("o/summary.json")
    memshell.run(DEMO, out="o", threads=1, overwrite=True)
    assert not os.path.exists("o.old-2")


def test_progress_reports_every_step():
    seen = []
    r = memshell.run(DEMO, threads=1, progress=seen.append)
    done = [p for p in seen if p["step_done"]]
    assert [p["parameter"] for p in done] == [s["parameter"] for s in r.records]
    assert all(p["steps"] == 6 for p in seen)
    assert set(seen[0]) == {"step", "steps", "parameter", "newton_iteration", "relative_residual",
                            "elapsed_s", "eta_s", "step_done"}
    assert any(p["newton_iteration"] > 0 for p in seen)


def test_ctrl_c_stops_the_run_and_keeps_the_converged_steps(in_tmp):
    def ctrl_c_after_two_steps(p):
        if p["step_done"] and p["step"] == 2:
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(memshell.Interrupted) as e:
        memshell.run(DEMO, out="o", threads=1, progress=ctrl_c_after_two_steps)
    assert isinstance(e.value, KeyboardInterrupt)
    r = e.value.result
    # The signal reaches the main thread while the solve goes on in the worker: the demo's
    # steps take milliseconds, so the next step may converge before the stop is seen.
    n = len(r.records)
    assert r.status == "interrupted" and 2 <= n < 6 and r.out == "o"
    assert json.loads(read("o/summary.json"))["status"] == "interrupted"
    assert len(read("o/history.csv").splitlines()) == n + 1
    # The steps kept are those of an uninterrupted run.
    assert r.records == memshell.run(DEMO, threads=1).records[:n]


def test_a_keyboard_interrupt_in_the_callback_is_a_ctrl_c():
    def stop(p):
        if p["step"] == 3:
            raise KeyboardInterrupt

    with pytest.raises(memshell.Interrupted) as e:
        memshell.run(DEMO, threads=1, progress=stop)
    assert e.value.result.status == "interrupted" and len(e.value.result.records) == 2


def test_an_exception_in_the_callback_stops_the_run_and_is_raised():
    def fail(p):
        if p["step"] == 2:
            raise ValueError("from the callback")

    with pytest.raises(ValueError, match="from the callback"):
        memshell.run(DEMO, threads=1, progress=fail)


def test_a_case_that_does_not_fit_its_mesh_writes_nothing(in_tmp):
    case = memshell.Case.load(DEMO, set=['boundary.0.loop="nowhere"'])
    with pytest.raises(memshell.InputError) as e:
        memshell.run(case, out="o")
    assert e.value.key == "boundary[0].loop" and "nowhere" in str(e.value)
    assert os.listdir(in_tmp) == []
    with pytest.raises(memshell.InputError) as e:
        memshell.run(DEMO, threads=-1)
    assert e.value.key == "threads"


def test_a_step_that_does_not_converge_raises_with_the_steps_before(in_tmp):
    case = memshell.Case.load(DEMO, set=["solver.max_iterations=1"])
    with pytest.raises(memshell.ConvergenceError) as e:
        memshell.run(case, out="o", threads=1)
    assert e.value.step == 0 and "did not converge" in str(e.value)
    assert e.value.result.status == "failed" and e.value.result.records == []
    assert "in o)" in str(e.value)  # the message names where the files went
    assert json.loads(read("o/summary.json"))["status"] == "failed"


def test_runs_in_threads_release_the_gil():
    # Two runs at once from two Python threads: each solve runs without the GIL, so neither
    # waits for the other, and the numbers are those of one run alone.
    alone = memshell.run(DEMO, threads=1).records
    results = [None, None]

    def one(i):
        case = memshell.Case.load(DEMO)
        results[i] = memshell.run(case, threads=1).records

    workers = [threading.Thread(target=one, args=(i,)) for i in range(2)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    assert results[0] == alone and results[1] == alone


def test_steps_is_a_dataframe_with_pandas():
    import pandas  # tools/setup-deps installs python3-pandas

    r = memshell.run(DEMO, threads=1)
    df = r.steps
    assert isinstance(df, pandas.DataFrame) and len(df) == len(r.records) == 6
    # One row per step, nested fields flattened, the numbers those of summary.json.
    assert list(df["parameter"]) == [s["parameter"] for s in r.records]
    assert list(df["energy.total"]) == [s["energy"]["total"] for s in r.records]
    assert list(df["measures.tip"]) == [s["measures"]["tip"] for s in r.records]
    assert list(df["step"]) == [s["step"] for s in r.records]
    assert list(df["smallest_eigenvalues"]) == [s["smallest_eigenvalues"] for s in r.records]
    assert df.iloc[-1]["measures.tip"] == r.final["measures"]["tip"]
    assert "converged" in repr(r) and "6 steps" in repr(r)


def test_steps_is_the_list_of_dicts_without_pandas(monkeypatch):
    r = memshell.run(DEMO, threads=1)
    # A None in sys.modules makes `import pandas` raise ImportError, as if not installed.
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(ImportError):
        import pandas  # noqa: F401
    assert isinstance(r.steps, list) and r.steps is r.records
    assert r.steps == r.summary["steps"] and len(r.steps) == 6
    assert r.steps[-1] == r.final
    assert r.surface(-1).mesh.source.endswith("step_0005.vtp")


def test_steps_of_a_run_without_converged_steps(in_tmp):
    case = memshell.Case.load(DEMO, set=["solver.max_iterations=1"])
    with pytest.raises(memshell.ConvergenceError) as e:
        memshell.run(case, threads=1)
    r = e.value.result
    assert len(r.steps) == 0 and r.records == [] and r.final is None
    with pytest.raises(IndexError, match="no converged step"):
        r.surface()


def test_verbose_prints_the_runs_log(capfd):
    memshell.run(DEMO, threads=1)
    assert capfd.readouterr().err == ""
    memshell.run(DEMO, threads=1, verbose=True)
    err = capfd.readouterr().err
    assert "scene: " in err and "step 1/6" in err and "step 6/6" in err
