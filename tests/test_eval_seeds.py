"""Style-variant checks over several seeds (``autosketch eval-seeds``)."""

import json

import pytest
from typer.testing import CliRunner

from autosketch.cli import app
from autosketch.errors import InputError
from autosketch.eval.seeds import load_results, seed_mean_records, variant_checks_over_seeds

PLAIN = {"width": 1.0, "darkness": 0.9, "wobble": 0.05, "cornerness": 0.2}


def _record(variant, new, given=PLAIN, ok=True):
    record = {
        "case": "c",
        "setup": "full",
        "variant": variant,
        "run": f"variant-{variant}" if variant else "full",
        "ok": ok,
    }
    if ok:
        record["scores"] = {"style_new": new, "style_input": given}
    else:
        record["error"] = "the run failed"
    return record


def _results(seed, plain_new, thick_new, straight_new):
    """One seed's eval: the plain run, a same-shape (thick) run and a straight run whose input
    is 0.1 more angular."""
    return {
        "settings": {"seed": seed},
        "runs": [
            _record(None, dict(PLAIN, cornerness=plain_new)),
            _record("thick", dict(PLAIN, width=2.0, cornerness=thick_new), dict(PLAIN, width=2.0)),
            _record("straight", dict(PLAIN, cornerness=straight_new), dict(PLAIN, cornerness=0.3)),
        ],
    }


# Seed 0 moves the straight run's new strokes the input's way, seed 1 the other way, and
# each seed's thick run moves as far as its straight run (noise); on the means the
# straight move (+0.15) is beyond the same-shape noise (0.1).
SEEDS = [_results(0, plain_new=0.0, thick_new=0.4, straight_new=0.4), _results(1, 0.4, 0.2, 0.3)]


def _straight(checks):
    (check,) = [c for c in checks["checks"] if c["variant"] == "straight"]
    return check


def test_one_seed_alone_cannot_tell_the_move_from_noise():
    from autosketch.eval.variants import variant_checks

    assert not _straight(variant_checks(SEEDS[0]["runs"]))["beyond_noise"]
    assert not _straight(variant_checks(SEEDS[1]["runs"]))["passed"]


def test_the_means_over_seeds_are_checked_as_one_run():
    checks = variant_checks_over_seeds(SEEDS)
    assert checks["seeds"] == [0, 1]
    straight = _straight(checks)
    assert straight["new_move"] == pytest.approx(0.15) and straight["noise"] == pytest.approx(0.1)
    assert straight["passed"] and straight["beyond_noise"]
    assert checks["pass_rates"]["straight"]["beyond_noise"] == 1


def test_a_failed_seed_is_left_out_of_the_mean():
    failed = {
        "settings": {"seed": 2},
        "runs": [_record(None, None), _record("thick", None, ok=False), _record("straight", None, ok=False)],
    }
    failed["runs"][0]["scores"]["style_new"] = None  # the plain run drew nothing measurable
    records = {r["variant"]: r for r in seed_mean_records(SEEDS + [failed])}
    assert records["straight"]["seeds"] == 2
    assert records["straight"]["scores"]["style_new"]["cornerness"] == pytest.approx(0.35)
    nothing = seed_mean_records([failed])
    assert not any(r["ok"] for r in nothing) and "no seed" in nothing[0]["error"]


@pytest.mark.parametrize(
    ("results", "message"),
    [
        (SEEDS[:1], "at least two"),
        ([SEEDS[0], SEEDS[0]], "repeat a seed"),
        ([SEEDS[0], {"settings": {"seed": 1}, "runs": [_record(None, PLAIN)]}], "variants=True"),
    ],
)
def test_results_that_cannot_be_combined_are_refused(results, message):
    with pytest.raises(InputError, match=message):
        variant_checks_over_seeds(results)


def test_load_results_refuses_what_is_not_an_eval(tmp_path):
    (tmp_path / "other.json").write_text(json.dumps({"runs": 3}))
    (tmp_path / "broken.json").write_text("{")
    for name, message in (
        ("missing.json", "no such file"),
        ("other.json", "not the results.json"),
        ("broken.json", "not readable JSON"),
    ):
        with pytest.raises(InputError, match=message):
            load_results(tmp_path / name)


def test_the_command_prints_the_table_and_writes_json_but_never_over_an_input(tmp_path):
    paths = []
    for result in SEEDS:
        paths.append(tmp_path / f"seed{result['settings']['seed']}.json")
        paths[-1].write_text(json.dumps(result))
    before = [p.read_bytes() for p in paths]
    runner = CliRunner()
    done = runner.invoke(app, ["eval-seeds", *map(str, paths), "--out", str(tmp_path / "seeds.json")])
    assert done.exit_code == 0, done.output
    assert "means over seeds 0, 1" in done.output and "| straight | cornerness | higher | 1/1 |" in done.output
    assert json.loads((tmp_path / "seeds.json").read_text())["pass_rates"]["straight"]["passed"] == 1
    refused = runner.invoke(app, ["eval-seeds", *map(str, paths), "--out", str(paths[0])])
    assert refused.exit_code == 2 and "refusing to overwrite the input file" in refused.output
    assert [p.read_bytes() for p in paths] == before
