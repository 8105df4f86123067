"""Misuse of the binary through ctypes: each call must return an error status (or NULL from
fmi2Instantiate), never crash. Every case runs in its own Python process (misuse_driver.py),
so a segfault or abort is reported as a failed test with its exit signal."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

DRIVER = Path(__file__).with_name("misuse_driver.py")
OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4


@pytest.fixture(scope="session")
def value_references(variables):
    vrs = {name: v.valueReference for name, v in variables.items()}
    # A value reference the model description does not use.
    vrs["__unused__"] = max(vrs.values()) + 1000
    return vrs


def run_case(case, shared_library, md, extracted, value_references):
    uri = (extracted / "resources").as_uri()
    r = subprocess.run(
        [sys.executable, str(DRIVER), case, str(shared_library), md.guid, uri, json.dumps(value_references)],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=str(DRIVER.parent),
    )
    assert r.returncode == 0, (
        f"misuse case {case!r} crashed or failed (exit {r.returncode}; negative = killed by that signal)\n"
        f"stdout:\n{r.stdout}\nstderr:\n{r.stderr}"
    )
    lines = [l for l in r.stdout.splitlines() if l.startswith("{")]
    assert lines, r.stdout + r.stderr
    out = json.loads(lines[-1])
    return out["result"], out["messages"]


@pytest.fixture
def case(shared_library, md, extracted, value_references):
    return lambda name: run_case(name, shared_library, md, extracted, value_references)


def test_instantiate_rejects_wrong_guid_and_bad_arguments(case):
    res, msgs = case("wrong_guid")
    assert res["right_guid_not_null"], "the GUID of the model description must be accepted"
    for key in ("wrong_guid_is_null", "null_guid_is_null", "null_name_is_null", "cosimulation_is_null"):
        assert res[key], f"{key}: fmi2Instantiate returned an instance ({res})"
    if res["null_callbacks_instance"]:
        assert res["null_callbacks_bad_call"] == ERROR, res
    assert any(m["status"] >= ERROR for m in msgs), "a rejected GUID should be logged as an error"


def test_wrong_call_order_is_an_error(case):
    res, msgs = case("call_order")
    for key in ("set_time_before_init", "get_real_in_instantiated", "get_derivatives_in_instantiated",
                "set_states_in_instantiated", "exit_init_before_enter",
                "new_discrete_states_in_instantiated", "enter_init_in_continuous_time", "setup_experiment_after_init",
                "set_parameter_in_continuous_time", "set_time_null_component", "get_real_null_component"):
        assert res[key] == ERROR, f"{key}: status {res[key]}, expected fmi2Error ({res})"
    assert res["free_null_survived"]
    assert any(m["status"] == ERROR for m in msgs), "illegal calls must be logged"


def test_null_pointers(case):
    res, _ = case("null_pointers")
    for key in ("get_real_0", "set_real_0", "get_integer_0", "set_integer_0", "get_boolean_0",
                "set_boolean_0", "get_string_0", "set_string_0", "get_event_indicators_0"):
        assert res[key] == OK, f"{key}: NULL arrays with length 0 must be accepted ({res})"
    for key in ("get_real_null_1", "get_real_null_values", "set_real_null_1", "set_real_null_values",
                "get_derivatives_null_9", "set_states_null_9", "get_states_null_9", "get_nominals_null_9",
                "completed_step_null_flags", "new_discrete_states_null", "get_derivatives_wrong_nx",
                "get_real_bad_vr"):
        assert res[key] == ERROR, f"{key}: status {res[key]}, expected fmi2Error ({res})"


def test_logger_with_percent_signs(case):
    """A printf-style logger (fmpy's vsnprintf proxy) must get messages it can format safely."""
    res, msgs = case("percent_logger")
    assert res["wrong_percent_guid_is_null"]
    assert res["instantiated"], "fmi2Instantiate refused the instance name a%s%n%d"
    assert res["set_time_before_init"] == ERROR
    assert res["get_real_bad_vr"] == ERROR
    assert msgs, "nothing was logged"
    for m in msgs:
        assert m["instance"] in ("a%s%n%d", ""), m
        # If the FMU quoted the name or GUID, vsnprintf must have reproduced it literally.
        if "a%" in m["message"]:
            assert "a%s%n%d" in m["message"], m
        if "{%" in m["message"]:
            assert "{%s%n%d%s%n}" in m["message"], m


def test_nan_input_and_infinite_states(case):
    """A NaN input is refused by SetReal, or it makes GetReal fail; never a NaN output."""
    import math

    res, _ = case("nan_input")
    if res["set_nan"] == OK:
        assert res["get_real_after_nan"] == ERROR, f"GetReal after a NaN input must fail ({res})"
    else:
        assert res["set_nan"] == ERROR, res
        # The value was refused: either the instance is now unusable, or the old value stands.
        if res["get_real_after_nan"] == OK:
            assert math.isfinite(res["theta_after_nan"]), res
        if res["get_T_A_after_nan"] == OK:
            assert res["T_A_after_nan"] == 288.0, res
    # Infinite states: refused when set, or the derivatives are not OK.
    assert res["set_inf_state"] == ERROR or res["get_derivatives_after_inf"] >= DISCARD, res


def test_many_instances_are_independent(case):
    res, _ = case("many_instances")
    assert res["set_a"] == OK and res["get_b"] == OK
    assert res["b_v_ref"] == 2.0, "setting an input on one instance changed another"
