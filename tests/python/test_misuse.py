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
    for key in ("wrong_guid_is_null", "null_guid_is_null", "null_name_is_null", "unknown_fmu_type_is_null"):
        assert res[key], f"{key}: fmi2Instantiate returned an instance ({res})"
    assert res["cosimulation_not_null"], "the FMU declares <CoSimulation>: fmi2CoSimulation must instantiate"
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
                "set_boolean_0", "get_string_0", "set_string_0"):
        assert res[key] == OK, f"{key}: NULL arrays with length 0 must be accepted ({res})"
    # ... but not where the function itself is illegal (SetInteger/Boolean/String in
    # Continuous-Time Mode), even with nothing to set.
    for key in ("set_integer_0_in_continuous_time", "set_boolean_0_in_continuous_time",
                "set_string_0_in_continuous_time"):
        assert res[key] == ERROR, f"{key}: status {res[key]}, expected fmi2Error ({res})"
    for key in ("get_real_null_1", "get_real_null_values", "set_real_null_1", "set_real_null_values",
                "get_derivatives_null_9", "set_states_null_9", "get_states_null_9", "get_nominals_null_9",
                "completed_step_null_flags", "new_discrete_states_null", "get_derivatives_wrong_nx",
                "get_real_bad_vr", "get_event_indicators_null_2", "get_event_indicators_wrong_nz"):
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


# --- Co-Simulation -----------------------------------------------------------------------------


def test_cs_do_step_outside_step_complete_is_an_error(case):
    res, _ = case("cs_step_before_init")
    assert res["do_step_after_init"] == OK, f"a first fmi2DoStep after initialization must work ({res})"
    for key in ("do_step_in_instantiated", "do_step_in_initialization_mode", "do_step_after_terminate",
                "do_step_on_model_exchange", "do_step_null_component"):
        assert res[key] == ERROR, f"{key}: status {res[key]}, expected fmi2Error ({res})"
    assert any("illegal call sequence" in m for m in res["msgs_instantiated"]), res["msgs_instantiated"]


def test_cs_non_positive_or_non_finite_step_is_an_error(case):
    res, _ = case("cs_bad_step")
    for key in ("negative", "zero", "nan", "inf", "minus_inf", "nan_communication_point",
                "inf_communication_point"):
        assert res[key] == ERROR, f"DoStep {key}: status {res[key]}, expected fmi2Error ({res})"
        assert res[f"msgs_{key}"], f"DoStep {key}: refused without a logged message"


def test_cs_wrong_communication_point_or_past_stop_time_is_an_error(case):
    res, _ = case("cs_wrong_communication_point")
    assert res["first_step"] == OK and res["first_step_2"] == OK, res
    # A master's accumulated time (0.1 + 0.1 + 0.1) and a step ending on stopTime are fine.
    assert res["consecutive_steps_to_stop_time"] == [OK] * 4, res
    for key in ("ahead_of_time", "repeat_old_point", "slightly_ahead", "past_stop_time"):
        assert res[key] == ERROR, f"{key}: status {res[key]}, expected fmi2Error ({res})"
    assert any("stopTime" in m for m in res["msgs_past_stop_time"]), res["msgs_past_stop_time"]


def test_cs_discard_then_step_failed(case):
    """A soil force crushing wheel A ends the step early with fmi2Discard: the FMU stays at
    the last accepted time, says it is terminated, and refuses to step on."""
    res, _ = case("cs_discard")
    assert res["do_step"] == DISCARD, f"DoStep over 0.1 s with F_A = -1e4 N: status {res['do_step']} ({res})"
    assert res["msgs_do_step"], "the Discard was not logged"
    status, t_last = res["last_successful_time"]
    assert status == OK, res
    # Measured: 0.0011775 s (R_A reaches R_closed = 0.0625 m).
    assert 0.0 < t_last < 0.1, f"fmi2LastSuccessfulTime = {t_last} is not inside the step (0, 0.1)"
    assert res["terminated"] == [OK, 1], f"fmi2GetBooleanStatus(fmi2Terminated) after a Discard: {res['terminated']}"
    assert res["do_step_status"][0] == DISCARD, res
    status, r_a = res["get_R_A"]
    assert status == OK and 0.0625 <= r_a < 0.07, f"R_A at the last successful time: {res['get_R_A']}"
    assert res["next_do_step"] == ERROR, f"DoStep after a Discard: status {res['next_do_step']}"
    assert any("illegal call sequence" in m for m in res["msgs_next_do_step"]), res["msgs_next_do_step"]
    assert res["b_do_step"] == DISCARD and res["b_do_step_again_from_start"] == ERROR, res
    # Step Failed -> Terminate, Reset -> a usable instance again.
    assert res["c_do_step"] == DISCARD, res
    assert res["c_terminate"] == OK and res["c_reset"] == OK, res
    assert res["c_do_step_after_reset"] == OK, res
    assert res["c_terminated_after_reset"] == [OK, 0], res


def test_cs_cancel_step_is_a_logged_error(case):
    res, _ = case("cs_cancel_step")
    for key in ("cancel_in_step_complete", "cancel_after_a_step", "cancel_in_instantiated", "cancel_null_component"):
        assert res[key] == ERROR, f"{key}: status {res[key]}, expected fmi2Error ({res})"
    assert any("fmi2CancelStep" in m for m in res["msgs_cancel"]), res["msgs_cancel"]


def test_cs_status_kinds(case):
    res, _ = case("cs_status")
    assert res["do_step_status"] == DISCARD, res
    assert res["msgs_do_step_status"], "fmi2GetStatus answered fmi2Discard without a message"
    assert res["pending_status"] == DISCARD, res
    assert res["last_successful_time_before_a_step"] == [OK, 0.0], res
    assert res["last_successful_time"] == [OK, 0.01], res
    assert res["last_successful_time_after_2_steps"] == [OK, 0.02], res
    assert res["start_5_last_successful_time_before_a_step"] == [OK, 5.0], res
    assert res["start_5_do_step"] == OK and res["start_5_last_successful_time"] == [OK, 5.25], res
    assert res["terminated"] == [OK, 0], res
    for key in ("real_status_other_kinds", "integer_status_kinds", "boolean_status_other_kinds",
                "string_status_kinds"):
        assert res[key] == [DISCARD] * len(res[key]), f"{key}: {res[key]}, expected fmi2Discard for each kind"
    assert res["do_step_after_queries"] == OK, "a status query spoiled the instance"
    assert res["real_status_null_value"] == ERROR, res
    assert res["status_in_instantiated"] == ERROR, res


def test_cs_input_derivatives_order_1_only(case):
    res, _ = case("cs_input_derivatives")
    assert res["order_1"] == OK and res["order_1_step"] == OK, res
    for key in ("order_2", "order_0", "not_an_input_output", "not_an_input_state", "not_an_input_parameter",
                "nan_value", "unknown_vr", "null_arrays", "on_model_exchange"):
        assert res[key] == ERROR, f"{key}: status {res[key]}, expected fmi2Error ({res})"
    # A ramp through 0 K inside the step: the step must not succeed.
    assert res["ramp_below_zero"] == OK, res
    assert res["ramp_below_zero_step"] >= DISCARD, f"a step with T_A ramped below 0 K returned {res['ramp_below_zero_step']}"
    assert res["msgs_ramp_below_zero_step"], res


def test_cs_output_derivatives_order_1_only(case):
    res, _ = case("cs_output_derivatives")
    status, dx_g = res["order_1"]
    assert status == OK, res
    # Speed mode at v = v_ref = 2 m/s, straight ahead: d x_G / dt = 2 m/s.
    assert abs(dx_g - 2.0) < 1e-9, f"d x_G / dt = {dx_g}, expected 2.0"
    for key in ("order_2", "order_0", "not_an_output", "unknown_vr", "on_model_exchange"):
        assert res[key] == ERROR, f"{key}: status {res[key]}, expected fmi2Error ({res})"


ME_FUNCTIONS = ("set_time", "get_derivatives", "set_continuous_states", "get_continuous_states",
                "get_nominals", "get_event_indicators", "enter_event_mode", "new_discrete_states",
                "enter_continuous_time_mode", "completed_integrator_step")


def test_cs_instance_refuses_model_exchange_functions_while_stepping(case):
    """Step Complete and Step Failed: every Model Exchange function is an error."""
    res, _ = case("cs_model_exchange_functions")
    bad = {k: v for k, v in res.items() if k.split(":")[0] in ("step_complete", "step_failed") and v != ERROR}
    assert not bad, f"Model Exchange functions not refused on a Co-Simulation instance: {bad}"
    assert len([k for k in res if k.startswith("step_")]) == 2 * len(ME_FUNCTIONS)


def test_cs_instance_refuses_model_exchange_functions_in_every_state(case):
    """FMI 2.0 section 4.2.4: the Co-Simulation state machine has none of the Model Exchange
    functions, so they are illegal in every state of a Co-Simulation instance (Instantiated,
    Initialization Mode, Terminated included)."""
    res, _ = case("cs_model_exchange_functions")
    bad = {k: v for k, v in res.items() if v != ERROR}
    assert not bad, f"Model Exchange functions answered (status) on a Co-Simulation instance: {bad}"


def test_non_physical_temperatures_are_refused(case):
    res, _ = case("cs_temperatures")
    for name in ("T_A", "T_B"):
        for value in ("0", "-5"):
            key = f"{name}={value}"
            for where in ("step_complete", "continuous_time"):
                assert res[f"{where}:{key}"] == ERROR, f"{where}: SetReal {key} returned {res[f'{where}:{key}']}"
            assert res[f"msgs_step_complete:{key}"], f"{key} refused without a message"
            # Before initialization: at once or, at the latest, at fmi2ExitInitializationMode.
            assert res[f"instantiated:{key}"] == ERROR or res.get(f"instantiated_exit_init:{key}") == ERROR, res
    # The declared range is the accepted one; 200 K on one wheel and 360 K on the other pull a
    # wheel off the floor at once: the step is accepted (fmi2OK) and the lift-off is reported
    # in the log (tests/lift_off.rs).
    assert res["T_A=500"] == OK and res["T_A=500.0001"] == ERROR, res
    assert res["T_A=200"] == OK and res["T_B=360"] == OK, res
    assert res["step_with_physical_temperatures"] == OK, res


def test_non_physical_parameter_is_refused(case):
    res, _ = case("cs_parameters")
    assert res["cs:L2_0=0.11"] == OK and res["cs:L2_0=0.11:exit_init"] == OK, res
    for kind in ("cs", "me"):
        for value in ("0", "-1", "1e+300"):
            r = res[f"{kind}:L2_0={value}"]
            refused = r["set"] == ERROR or r.get("enter_init") == ERROR or r.get("exit_init") == ERROR
            assert refused, f"{kind}: L2_0 = {value} was accepted through initialization ({r})"
            assert "get_E_pot" not in r, r
            if value != "1e+300":
                # (For 1e300 the FMU refuses with "E_pot = inf is not finite", not by name.)
                assert any("L2_0" in m for m in r["messages"]), f"{kind}: L2_0 = {value}: no message names L2_0 ({r})"


def test_state_blob_with_valid_checksum_but_invalid_values_is_refused(case):
    res, _ = case("cs_state_blob")
    assert res["checksum_ok"], "the FNV-1a 32 checksum of this test does not match the FMU's"
    layout = res["layout"]
    assert layout["interface"] == 1 and layout["time"] == 0.01, layout
    assert layout["tolerance"] == [1, 1e-6] and layout["stop_time"] == [1, 10.0], layout
    # Controls: the blob itself and valid re-checksummed patches restore and step.
    for key in ("unchanged", "tolerance_1e-7", "stop_time_20"):
        assert res[key] == [OK, OK, OK], f"{key}: deserialize, set, step gave {res[key]}"
    for key in ("tolerance_nan_old_checksum", "tolerance_nan", "tolerance_minus_1", "tolerance_inf",
                "tolerance_0", "stop_time_nan", "stop_time_minus_1", "stop_time_inf", "time_nan",
                "h_next_nan", "h_next_0"):
        assert res[key] == [ERROR], f"{key}: the patched blob was not refused by fmi2DeSerializeFMUstate ({res[key]})"
    r = res["cs_blob_into_model_exchange"]
    assert ERROR in r and r[-1] == ERROR, f"a Co-Simulation state restored into a Model Exchange instance: {r}"
