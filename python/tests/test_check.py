"""laden.check reports what `laden check` prints, as a dict."""
import laden
from conftest import run_program


def test_check_reports_what_the_program_prints(fall_case, laden_binary):
    report = laden.check(fall_case, set={"case.end_time": 0.05})
    program = run_program(laden_binary, "check", fall_case, "--set", "case.end_time=0.05")
    assert program.returncode == 0, program.stderr
    lines = program.stdout.splitlines()
    assert lines[0] == report["memory"]["text"]
    assert lines[1] == f"{fall_case}: valid ({report['fluid_method']} method, end time {report['end_time']} s)"
    assert report["case"] == "fall" and report["fluid_method"] == "none" and report["end_time"] == 0.05
    items = report["memory"]["items"]
    assert report["memory"]["total_bytes"] == report["memory"]["base_bytes"] + sum(i["bytes"] for i in items)
    spheres = [i for i in items if "sphere" in i["what"].lower()]
    assert spheres and spheres[0]["count"] == 1


def test_check_parameters_are_those_the_run_writes(tmp_path, fall_case):
    overrides = {"solids.diameter": 0.003, "case.end_time": 0.02, "solids.spheres[0].position": [0.02, 0.02, 0.1]}
    report = laden.check(fall_case, set=overrides)
    assert report["parameters"]["solids.diameter"] == 0.003
    assert report["parameters"]["solids.spheres[0].position"] == [0.02, 0.02, 0.1]
    run = laden.run(fall_case, set=overrides, out=tmp_path / "out", threads=1)
    assert report["parameters"] == run.summary["parameters"]
    assert report["resolved_toml"] == (tmp_path / "out" / "case.resolved.toml").read_text()
    assert not any(tmp_path.glob("laden-check*"))
