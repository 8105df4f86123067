"""Calls the FMU's shared library through ctypes in ways the FMI 2.0 standard forbids or that
an importer gets wrong, and prints what came back as one JSON line on stdout.

Run by test_misuse.py in a subprocess, so that a crash of the FMU (a segfault, an abort from a
Rust panic crossing the C ABI) fails the test instead of killing pytest:

    python misuse_driver.py CASE SHARED_LIBRARY GUID RESOURCE_URI VR_JSON

VR_JSON maps variable names to value references (read from modelDescription.xml by the test).
The logger is fmpy's native proxy, a real printf-style formatter (vsnprintf), so a message
whose format string carried an unescaped `%s` or `%n` would read or write through garbage.
"""

import ctypes
import json
import math
import sys
from ctypes import POINTER, byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2EventInfo
from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE
from fmpy.logging import addLoggerProxy

OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
MODEL_EXCHANGE, CO_SIMULATION = 0, 1
# fmi2StatusKind
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = 0, 1, 2, 3

messages = []


def _logger(env, instance_name, status, category, message):
    messages.append(
        {
            "instance": (instance_name or b"").decode(errors="replace"),
            "status": status,
            "category": (category or b"").decode(errors="replace"),
            "message": (message or b"").decode(errors="replace"),
        }
    )


_libc = ctypes.CDLL(None)
_libc.calloc.restype = c_void_p
_libc.calloc.argtypes = [c_size_t, c_size_t]
_libc.free.argtypes = [c_void_p]


def callbacks():
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(_logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(_libc.calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(_libc.free)
    # stepFinished and componentEnvironment stay NULL (a fresh Structure is zeroed).
    # Replace the logger with fmpy's C proxy, which formats the variadic arguments with
    # vsnprintf and then calls _logger with the finished text.
    addLoggerProxy(byref(cb))
    return cb


class Fmu:
    def __init__(self, path, guid, uri):
        self.lib = ctypes.CDLL(path)
        self.guid = guid.encode()
        self.uri = uri.encode()
        self.cb = callbacks()  # kept alive as long as the instances
        L = self.lib
        L.fmi2Instantiate.restype = c_void_p
        L.fmi2Instantiate.argtypes = [c_char_p, c_int, c_char_p, c_char_p, c_void_p, c_int, c_int]
        L.fmi2FreeInstance.restype = None
        L.fmi2FreeInstance.argtypes = [c_void_p]
        L.fmi2SetupExperiment.argtypes = [c_void_p, c_int, c_double, c_double, c_int, c_double]
        for name in ("fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
                     "fmi2EnterContinuousTimeMode", "fmi2EnterEventMode", "fmi2Terminate", "fmi2Reset"):
            getattr(L, name).argtypes = [c_void_p]
        L.fmi2NewDiscreteStates.argtypes = [c_void_p, POINTER(fmi2EventInfo)]
        L.fmi2SetTime.argtypes = [c_void_p, c_double]
        for name in ("fmi2GetReal", "fmi2SetReal"):
            getattr(L, name).argtypes = [c_void_p, c_void_p, c_size_t, c_void_p]
        for name in ("fmi2GetInteger", "fmi2SetInteger", "fmi2GetBoolean", "fmi2SetBoolean",
                     "fmi2GetString", "fmi2SetString"):
            getattr(L, name).argtypes = [c_void_p, c_void_p, c_size_t, c_void_p]
        for name in ("fmi2SetContinuousStates", "fmi2GetContinuousStates", "fmi2GetDerivatives",
                     "fmi2GetEventIndicators", "fmi2GetNominalsOfContinuousStates"):
            getattr(L, name).argtypes = [c_void_p, c_void_p, c_size_t]
        L.fmi2CompletedIntegratorStep.argtypes = [c_void_p, c_int, c_void_p, c_void_p]
        # Co-Simulation.
        L.fmi2DoStep.argtypes = [c_void_p, c_double, c_double, c_int]
        L.fmi2CancelStep.argtypes = [c_void_p]
        for name in ("fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
                     "fmi2GetBooleanStatus", "fmi2GetStringStatus"):
            getattr(L, name).argtypes = [c_void_p, c_int, c_void_p]
        for name in ("fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives"):
            getattr(L, name).argtypes = [c_void_p, c_void_p, c_size_t, c_void_p, c_void_p]
        # FMU states.
        L.fmi2GetFMUstate.argtypes = [c_void_p, POINTER(c_void_p)]
        L.fmi2SetFMUstate.argtypes = [c_void_p, c_void_p]
        L.fmi2FreeFMUstate.argtypes = [c_void_p, POINTER(c_void_p)]
        L.fmi2SerializedFMUstateSize.argtypes = [c_void_p, c_void_p, POINTER(c_size_t)]
        L.fmi2SerializeFMUstate.argtypes = [c_void_p, c_void_p, c_void_p, c_size_t]
        L.fmi2DeSerializeFMUstate.argtypes = [c_void_p, c_void_p, c_size_t, POINTER(c_void_p)]

    def instantiate(self, name=b"misuse", guid=None, uri=None, logging_on=1, fmu_type=MODEL_EXCHANGE):
        return self.lib.fmi2Instantiate(
            name, fmu_type, self.guid if guid is None else guid,
            self.uri if uri is None else uri, ctypes.addressof(self.cb), 0, logging_on)

    def cs_instance(self, name=b"misuse-cs", tolerance=None, stop_time=None, setup=None):
        """A Co-Simulation instance in Step Complete (initialized) at t = 0. `setup(c)` runs
        in Initialization Mode (set inputs or parameters there)."""
        L = self.lib
        c = self.instantiate(name=name, fmu_type=CO_SIMULATION)
        assert c, "fmi2Instantiate(fmi2CoSimulation) returned NULL"
        assert L.fmi2SetupExperiment(
            c, tolerance is not None, tolerance or 0.0, 0.0, stop_time is not None, stop_time or 0.0) == OK
        assert L.fmi2EnterInitializationMode(c) == OK
        if setup is not None:
            setup(c)
        assert L.fmi2ExitInitializationMode(c) == OK
        return c

    def to_continuous_time(self, c):
        L = self.lib
        assert L.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
        assert L.fmi2EnterInitializationMode(c) == OK
        assert L.fmi2ExitInitializationMode(c) == OK
        info = fmi2EventInfo()
        info.newDiscreteStatesNeeded = 1
        while info.newDiscreteStatesNeeded:
            assert L.fmi2NewDiscreteStates(c, byref(info)) == OK
        assert L.fmi2EnterContinuousTimeMode(c) == OK


def reals(*v):
    return (c_double * len(v))(*v)


def vrs(*v):
    return (c_uint * len(v))(*v)


def case_wrong_guid(f, vr):
    out = {}
    c = f.instantiate(guid=b"{00000000-0000-0000-0000-000000000000}")
    out["wrong_guid_is_null"] = c is None
    c = f.instantiate(guid=None)
    out["right_guid_not_null"] = c is not None
    if c:
        f.lib.fmi2FreeInstance(c)
    c = f.lib.fmi2Instantiate(b"x", MODEL_EXCHANGE, None, f.uri, ctypes.addressof(f.cb), 0, 1)
    out["null_guid_is_null"] = c is None
    c = f.lib.fmi2Instantiate(None, MODEL_EXCHANGE, f.guid, f.uri, ctypes.addressof(f.cb), 0, 1)
    out["null_name_is_null"] = c is None
    # NULL callbacks: refusing is fine, and so is an instance that then never calls them.
    c = f.lib.fmi2Instantiate(b"x", MODEL_EXCHANGE, f.guid, f.uri, None, 0, 1)
    out["null_callbacks_instance"] = c is not None
    if c:
        out["null_callbacks_bad_call"] = f.lib.fmi2SetTime(c, 0.0)
        f.lib.fmi2FreeInstance(c)
    # The FMU implements both interfaces: fmi2CoSimulation gives an instance, an unknown
    # fmuType does not.
    c = f.lib.fmi2Instantiate(b"x", CO_SIMULATION, f.guid, f.uri, ctypes.addressof(f.cb), 0, 1)
    out["cosimulation_not_null"] = c is not None
    if c:
        f.lib.fmi2FreeInstance(c)
    c = f.lib.fmi2Instantiate(b"x", 2, f.guid, f.uri, ctypes.addressof(f.cb), 0, 1)
    out["unknown_fmu_type_is_null"] = c is None
    return out


def each_on_a_fresh_instance(f, checks, continuous_time):
    """Run every check on its own instance: an fmi2Error moves an instance to the Error
    state, where other calls are legal or illegal for other reasons."""
    out = {}
    for key, call in checks.items():
        c = f.instantiate()
        assert c
        if continuous_time:
            f.to_continuous_time(c)
        out[key] = call(c)
        f.lib.fmi2FreeInstance(c)
    return out


def each_on_a_fresh_cs_instance(f, checks, **kw):
    """As each_on_a_fresh_instance, on Co-Simulation instances in Step Complete at t = 0."""
    out = {}
    for key, call in checks.items():
        c = f.cs_instance(**kw)
        out[key] = call(c)
        f.lib.fmi2FreeInstance(c)
    return out


def case_call_order(f, vr):
    L = f.lib
    x = vrs(vr["x"])
    out = each_on_a_fresh_instance(f, {
        "set_time_before_init": lambda c: L.fmi2SetTime(c, 0.0),
        "get_real_in_instantiated": lambda c: L.fmi2GetReal(c, x, 1, reals(0.0)),
        "get_derivatives_in_instantiated": lambda c: L.fmi2GetDerivatives(c, reals(*[0.0] * 9), 9),
        "set_states_in_instantiated": lambda c: L.fmi2SetContinuousStates(c, reals(*[0.0] * 9), 9),
        "exit_init_before_enter": lambda c: L.fmi2ExitInitializationMode(c),
        "new_discrete_states_in_instantiated": lambda c: L.fmi2NewDiscreteStates(c, byref(fmi2EventInfo())),
    }, continuous_time=False)
    out.update(each_on_a_fresh_instance(f, {
        "enter_init_in_continuous_time": lambda c: L.fmi2EnterInitializationMode(c),
        "setup_experiment_after_init": lambda c: L.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
        "set_parameter_in_continuous_time": lambda c: L.fmi2SetInteger(
            c, vrs(vr["drive_mode"]), 1, (c_int * 1)(2)),
    }, continuous_time=True))
    # A NULL component must not be dereferenced.
    out["set_time_null_component"] = L.fmi2SetTime(None, 0.0)
    out["get_real_null_component"] = L.fmi2GetReal(None, x, 1, reals(0.0))
    L.fmi2FreeInstance(None)
    out["free_null_survived"] = True
    return out


def case_null_pointers(f, vr):
    L = f.lib
    ok_checks = {
        # nvr = 0 with NULL arrays is legal and does nothing.
        "get_real_0": lambda c: L.fmi2GetReal(c, None, 0, None),
        "set_real_0": lambda c: L.fmi2SetReal(c, None, 0, None),
        "get_integer_0": lambda c: L.fmi2GetInteger(c, None, 0, None),
        "get_boolean_0": lambda c: L.fmi2GetBoolean(c, None, 0, None),
        "get_string_0": lambda c: L.fmi2GetString(c, None, 0, None),
    }
    # fmi2SetInteger/Boolean/String are legal in Instantiated (and Initialization, Event) Mode
    # only (FMI 2.0 section 3.2.3): there nvr = 0 is OK, in Continuous-Time Mode an error even
    # with nvr = 0.
    instantiated_ok_checks = {
        "set_integer_0": lambda c: L.fmi2SetInteger(c, None, 0, None),
        "set_boolean_0": lambda c: L.fmi2SetBoolean(c, None, 0, None),
        "set_string_0": lambda c: L.fmi2SetString(c, None, 0, None),
    }
    continuous_time_error_checks = {
        "set_integer_0_in_continuous_time": lambda c: L.fmi2SetInteger(c, None, 0, None),
        "set_boolean_0_in_continuous_time": lambda c: L.fmi2SetBoolean(c, None, 0, None),
        "set_string_0_in_continuous_time": lambda c: L.fmi2SetString(c, None, 0, None),
    }
    error_checks = {
        # NULL arrays with a nonzero length are errors, not crashes.
        "get_real_null_1": lambda c: L.fmi2GetReal(c, None, 1, None),
        "get_real_null_values": lambda c: L.fmi2GetReal(c, vrs(vr["x"]), 1, None),
        "set_real_null_1": lambda c: L.fmi2SetReal(c, None, 1, None),
        "set_real_null_values": lambda c: L.fmi2SetReal(c, vrs(vr["v_ref"]), 1, None),
        "get_derivatives_null_9": lambda c: L.fmi2GetDerivatives(c, None, 9),
        "set_states_null_9": lambda c: L.fmi2SetContinuousStates(c, None, 9),
        "get_states_null_9": lambda c: L.fmi2GetContinuousStates(c, None, 9),
        "get_nominals_null_9": lambda c: L.fmi2GetNominalsOfContinuousStates(c, None, 9),
        "completed_step_null_flags": lambda c: L.fmi2CompletedIntegratorStep(c, 1, None, None),
        "new_discrete_states_null": lambda c: L.fmi2NewDiscreteStates(c, None),
        # The robot has two event indicators (N_A, N_B): NULL for them, or another count.
        "get_event_indicators_null_2": lambda c: L.fmi2GetEventIndicators(c, None, 2),
        "get_event_indicators_wrong_nz": lambda c: L.fmi2GetEventIndicators(c, None, 0),
        # A wrong number of states is an error.
        "get_derivatives_wrong_nx": lambda c: L.fmi2GetDerivatives(c, reals(*[0.0] * 3), 3),
        # An unknown value reference is an error.
        "get_real_bad_vr": lambda c: L.fmi2GetReal(c, vrs(vr["__unused__"]), 1, reals(0.0)),
    }
    out = each_on_a_fresh_instance(f, ok_checks, continuous_time=True)
    out.update(each_on_a_fresh_instance(f, instantiated_ok_checks, continuous_time=False))
    out.update(each_on_a_fresh_instance(f, continuous_time_error_checks, continuous_time=True))
    out.update(each_on_a_fresh_instance(f, error_checks, continuous_time=True))
    return out


def case_percent_logger(f, vr):
    L = f.lib
    name = b"a%s%n%d"
    out = {}
    c = f.instantiate(name=name, guid=b"{%s%n%d%s%n}")
    out["wrong_percent_guid_is_null"] = c is None
    # A resource URI with invalid percent escapes: accepted or refused, but no crash.
    c = f.instantiate(name=name, uri=b"file:///no/such/%s%n%d/resources")
    out["bad_uri_instantiated"] = c is not None
    if c:
        L.fmi2FreeInstance(c)
    for key, call in {
        "set_time_before_init": lambda c: L.fmi2SetTime(c, 0.0),
        "get_real_bad_vr": lambda c: L.fmi2GetReal(c, vrs(vr["__unused__"]), 1, reals(0.0)),
    }.items():
        c = f.instantiate(name=name)
        out["instantiated"] = c is not None
        if not c:
            break
        out[key] = call(c)
        L.fmi2FreeInstance(c)
    return out


def case_nan_input(f, vr):
    L = f.lib
    c = f.instantiate()
    assert c
    f.to_continuous_time(c)
    out = {"set_nan": L.fmi2SetReal(c, vrs(vr["T_A"]), 1, reals(math.nan))}
    value = reals(0.0)
    out["get_real_after_nan"] = L.fmi2GetReal(c, vrs(vr["theta"]), 1, value)
    out["theta_after_nan"] = value[0]
    out["get_T_A_after_nan"] = L.fmi2GetReal(c, vrs(vr["T_A"]), 1, value)
    out["T_A_after_nan"] = value[0]
    out["get_derivatives_after_nan"] = L.fmi2GetDerivatives(c, reals(*[0.0] * 9), 9)
    L.fmi2FreeInstance(c)
    c = f.instantiate()
    f.to_continuous_time(c)
    out["set_inf_state"] = L.fmi2SetContinuousStates(c, reals(*([math.inf] * 9)), 9)
    out["get_derivatives_after_inf"] = L.fmi2GetDerivatives(c, reals(*[0.0] * 9), 9)
    L.fmi2FreeInstance(c)
    return out


def case_many_instances(f, vr):
    L = f.lib
    for _ in range(500):
        c = f.instantiate(logging_on=0)
        assert c
        L.fmi2FreeInstance(c)
    a, b = f.instantiate(name=b"a"), f.instantiate(name=b"b")
    f.to_continuous_time(a)
    f.to_continuous_time(b)
    x = reals(0.0)
    out = {"set_a": L.fmi2SetReal(a, vrs(vr["v_ref"]), 1, reals(1.0)), "get_b": L.fmi2GetReal(b, vrs(vr["v_ref"]), 1, x)}
    out["b_v_ref"] = x[0]
    L.fmi2FreeInstance(a)
    L.fmi2FreeInstance(b)
    return out


# --- Co-Simulation --------------------------------------------------------------------------


def logged(call):
    """(status, messages logged during the call) of call()."""
    n = len(messages)
    status = call()
    return status, [m["message"] for m in messages[n:]]


def status_query(fn, c, kind, ctype):
    value = ctype()
    status = fn(c, kind, byref(value))
    return status, value.value


def set_real(L, c, vr, value):
    return L.fmi2SetReal(c, vrs(vr), 1, reals(value))


def get_real(L, c, vr):
    value = reals(math.nan)
    status = L.fmi2GetReal(c, vrs(vr), 1, value)
    return status, value[0]


def case_cs_step_before_init(f, vr):
    L = f.lib
    out = {}
    c = f.instantiate(fmu_type=CO_SIMULATION)
    out["do_step_in_instantiated"], out["msgs_instantiated"] = logged(lambda: L.fmi2DoStep(c, 0.0, 1e-3, 1))
    L.fmi2FreeInstance(c)
    c = f.instantiate(fmu_type=CO_SIMULATION)
    assert L.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
    assert L.fmi2EnterInitializationMode(c) == OK
    out["do_step_in_initialization_mode"] = L.fmi2DoStep(c, 0.0, 1e-3, 1)
    L.fmi2FreeInstance(c)
    c = f.cs_instance()
    out["do_step_after_init"] = L.fmi2DoStep(c, 0.0, 1e-3, 1)
    out["terminate"] = L.fmi2Terminate(c)
    out["do_step_after_terminate"] = L.fmi2DoStep(c, 1e-3, 1e-3, 1)
    L.fmi2FreeInstance(c)
    # A Model Exchange instance has no fmi2DoStep.
    c = f.instantiate()
    f.to_continuous_time(c)
    out["do_step_on_model_exchange"] = L.fmi2DoStep(c, 0.0, 1e-3, 1)
    L.fmi2FreeInstance(c)
    out["do_step_null_component"] = L.fmi2DoStep(None, 0.0, 1e-3, 1)
    return out


def case_cs_bad_step(f, vr):
    L = f.lib
    out = {}
    for key, (t, h) in {
        "negative": (0.0, -1e-3),
        "zero": (0.0, 0.0),
        "nan": (0.0, math.nan),
        "inf": (0.0, math.inf),
        "minus_inf": (0.0, -math.inf),
        "nan_communication_point": (math.nan, 1e-3),
        "inf_communication_point": (math.inf, 1e-3),
    }.items():
        c = f.cs_instance()
        out[key], out[f"msgs_{key}"] = logged(lambda: L.fmi2DoStep(c, t, h, 1))
        L.fmi2FreeInstance(c)
    return out


def case_cs_wrong_communication_point(f, vr):
    L = f.lib
    out = {}
    c = f.cs_instance()
    out["ahead_of_time"], out["msgs_ahead"] = logged(lambda: L.fmi2DoStep(c, 0.5, 1e-3, 1))
    L.fmi2FreeInstance(c)
    c = f.cs_instance()
    out["first_step"] = L.fmi2DoStep(c, 0.0, 0.01, 1)
    out["repeat_old_point"] = L.fmi2DoStep(c, 0.0, 0.01, 1)
    L.fmi2FreeInstance(c)
    c = f.cs_instance()
    out["first_step_2"] = L.fmi2DoStep(c, 0.0, 0.01, 1)
    out["slightly_ahead"] = L.fmi2DoStep(c, 0.01 + 1e-6, 0.01, 1)
    L.fmi2FreeInstance(c)
    # Control: consecutive steps with a master's accumulated time (0.1 + 0.1 + 0.1 is
    # 0.30000000000000004, not 0.3), and a step that ends exactly at the stop time.
    c = f.cs_instance(stop_time=0.4)
    t, steps = 0.0, []
    for _ in range(3):
        steps.append(L.fmi2DoStep(c, t, 0.1, 1))
        t += 0.1
    steps.append(L.fmi2DoStep(c, t, 0.4 - t, 1))
    out["consecutive_steps_to_stop_time"] = steps
    L.fmi2FreeInstance(c)
    c = f.cs_instance(stop_time=1.0)
    out["past_stop_time"], out["msgs_past_stop_time"] = logged(lambda: L.fmi2DoStep(c, 0.0, 1.5, 1))
    L.fmi2FreeInstance(c)
    return out


def provoke_discard(f, L, vr, out, prefix=""):
    """A CS instance whose wheel A is crushed by a soil force of -1e4 N (negative closes the
    wheel): its radius reaches R_closed, the edge of the origami domain, about 1.2 ms into the
    step from 0 to 0.1 s. (+1e4 N does not do it: the wheel stiffens as it opens and stays just
    below its open radius.)"""
    c = f.cs_instance()
    assert set_real(L, c, vr["F_A"], -1e4) == OK
    out[prefix + "do_step"], out[prefix + "msgs_do_step"] = logged(lambda: L.fmi2DoStep(c, 0.0, 0.1, 1))
    return c


def case_cs_discard(f, vr):
    L = f.lib
    out = {}
    c = provoke_discard(f, L, vr, out)
    out["last_successful_time"] = status_query(L.fmi2GetRealStatus, c, LAST_SUCCESSFUL_TIME, c_double)
    out["terminated"] = status_query(L.fmi2GetBooleanStatus, c, TERMINATED, c_int)
    out["do_step_status"] = status_query(L.fmi2GetStatus, c, DO_STEP_STATUS, c_int)
    out["get_R_A"] = get_real(L, c, vr["R_A"])
    # fmi2Discard leaves the instance in Step Failed: no further fmi2DoStep, from the last
    # successful time or from the old communication point.
    t_last = out["last_successful_time"][1]
    out["next_do_step"], out["msgs_next_do_step"] = logged(lambda: L.fmi2DoStep(c, t_last, 0.01, 1))
    L.fmi2FreeInstance(c)
    c = provoke_discard(f, L, vr, out, prefix="b_")
    out["b_do_step_again_from_start"] = L.fmi2DoStep(c, 0.0, 0.1, 1)
    L.fmi2FreeInstance(c)
    # Step Failed allows fmi2Terminate and fmi2Reset; after a Reset the instance works again.
    c = provoke_discard(f, L, vr, out, prefix="c_")
    out["c_terminate"] = L.fmi2Terminate(c)
    out["c_reset"] = L.fmi2Reset(c)
    assert L.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
    assert L.fmi2EnterInitializationMode(c) == OK
    assert L.fmi2ExitInitializationMode(c) == OK
    out["c_do_step_after_reset"] = L.fmi2DoStep(c, 0.0, 0.1, 1)
    out["c_terminated_after_reset"] = status_query(L.fmi2GetBooleanStatus, c, TERMINATED, c_int)
    L.fmi2FreeInstance(c)
    return out


def case_cs_cancel_step(f, vr):
    L = f.lib
    out = {}
    c = f.cs_instance()
    out["cancel_in_step_complete"], out["msgs_cancel"] = logged(lambda: L.fmi2CancelStep(c))
    L.fmi2FreeInstance(c)
    c = f.cs_instance()
    assert L.fmi2DoStep(c, 0.0, 0.01, 1) == OK
    out["cancel_after_a_step"] = L.fmi2CancelStep(c)
    L.fmi2FreeInstance(c)
    c = f.instantiate(fmu_type=CO_SIMULATION)
    out["cancel_in_instantiated"] = L.fmi2CancelStep(c)
    L.fmi2FreeInstance(c)
    out["cancel_null_component"] = L.fmi2CancelStep(None)
    return out


def case_cs_status(f, vr):
    L = f.lib
    out = {}
    c = f.cs_instance()
    out["last_successful_time_before_a_step"] = status_query(L.fmi2GetRealStatus, c, LAST_SUCCESSFUL_TIME, c_double)
    assert L.fmi2DoStep(c, 0.0, 0.01, 1) == OK
    out["do_step_status"], out["msgs_do_step_status"] = logged(
        lambda: L.fmi2GetStatus(c, DO_STEP_STATUS, byref(c_int(-1))))
    out["pending_status"] = status_query(L.fmi2GetStatus, c, PENDING_STATUS, c_int)[0]
    out["last_successful_time"] = status_query(L.fmi2GetRealStatus, c, LAST_SUCCESSFUL_TIME, c_double)
    out["real_status_other_kinds"] = [
        status_query(L.fmi2GetRealStatus, c, k, c_double)[0] for k in (DO_STEP_STATUS, PENDING_STATUS, TERMINATED, 99, -1)]
    out["integer_status_kinds"] = [
        status_query(L.fmi2GetIntegerStatus, c, k, c_int)[0] for k in (DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED, 99)]
    out["terminated"] = status_query(L.fmi2GetBooleanStatus, c, TERMINATED, c_int)
    out["boolean_status_other_kinds"] = [
        status_query(L.fmi2GetBooleanStatus, c, k, c_int)[0] for k in (DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, 99)]
    out["string_status_kinds"] = [
        status_query(L.fmi2GetStringStatus, c, k, c_char_p)[0] for k in (DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED)]
    # The queries answered fmi2Discard without spoiling the instance.
    out["do_step_after_queries"] = L.fmi2DoStep(c, 0.01, 0.01, 1)
    out["last_successful_time_after_2_steps"] = status_query(L.fmi2GetRealStatus, c, LAST_SUCCESSFUL_TIME, c_double)
    out["real_status_null_value"] = L.fmi2GetRealStatus(c, LAST_SUCCESSFUL_TIME, None)
    L.fmi2FreeInstance(c)
    # Status of an instance whose experiment starts at t = 5.
    c = f.instantiate(fmu_type=CO_SIMULATION)
    assert L.fmi2SetupExperiment(c, 0, 0.0, 5.0, 0, 0.0) == OK
    assert L.fmi2EnterInitializationMode(c) == OK
    assert L.fmi2ExitInitializationMode(c) == OK
    out["start_5_last_successful_time_before_a_step"] = status_query(L.fmi2GetRealStatus, c, LAST_SUCCESSFUL_TIME, c_double)
    out["start_5_do_step"] = L.fmi2DoStep(c, 5.0, 0.25, 1)
    out["start_5_last_successful_time"] = status_query(L.fmi2GetRealStatus, c, LAST_SUCCESSFUL_TIME, c_double)
    L.fmi2FreeInstance(c)
    # Not in Instantiated (no experiment yet).
    c = f.instantiate(fmu_type=CO_SIMULATION)
    out["status_in_instantiated"] = status_query(L.fmi2GetRealStatus, c, LAST_SUCCESSFUL_TIME, c_double)[0]
    L.fmi2FreeInstance(c)
    return out


def case_cs_input_derivatives(f, vr):
    L = f.lib
    one = (c_int * 1)

    def der(c, name, order, value):
        return L.fmi2SetRealInputDerivatives(c, vrs(vr[name]), 1, one(order), reals(value))

    out = each_on_a_fresh_cs_instance(f, {
        "order_2": lambda c: der(c, "T_A", 2, 1.0),
        "order_0": lambda c: der(c, "T_A", 0, 1.0),
        "not_an_input_output": lambda c: der(c, "theta", 1, 1.0),
        "not_an_input_state": lambda c: der(c, "x", 1, 1.0),
        "not_an_input_parameter": lambda c: der(c, "L2_0", 1, 1.0),
        "nan_value": lambda c: der(c, "T_A", 1, math.nan),
        "unknown_vr": lambda c: L.fmi2SetRealInputDerivatives(c, vrs(vr["__unused__"]), 1, one(1), reals(1.0)),
        "null_arrays": lambda c: L.fmi2SetRealInputDerivatives(c, None, 1, None, None),
    })
    # Control: order 1 is accepted and a step runs with the ramp.
    c = f.cs_instance()
    out["order_1"] = der(c, "T_A", 1, 10.0)
    out["order_1_step"] = L.fmi2DoStep(c, 0.0, 0.1, 1)
    L.fmi2FreeInstance(c)
    # A ramp that makes T_A negative within the step (288 K - 1e4 K/s * 0.1 s): the step
    # cannot be taken with a non-physical temperature.
    c = f.cs_instance()
    out["ramp_below_zero"] = der(c, "T_A", 1, -1e4)
    out["ramp_below_zero_step"], out["msgs_ramp_below_zero_step"] = logged(lambda: L.fmi2DoStep(c, 0.0, 0.1, 1))
    L.fmi2FreeInstance(c)
    c = f.instantiate()
    f.to_continuous_time(c)
    out["on_model_exchange"] = der(c, "T_A", 1, 1.0)
    L.fmi2FreeInstance(c)
    return out


def case_cs_output_derivatives(f, vr):
    L = f.lib
    one = (c_int * 1)

    def der(c, name, order):
        value = reals(math.nan)
        status = L.fmi2GetRealOutputDerivatives(c, vrs(vr[name]), 1, one(order), value)
        return status, value[0]

    out = each_on_a_fresh_cs_instance(f, {
        "order_2": lambda c: der(c, "x_G", 2)[0],
        "order_0": lambda c: der(c, "x_G", 0)[0],
        "not_an_output": lambda c: der(c, "T_A", 1)[0],
        "unknown_vr": lambda c: L.fmi2GetRealOutputDerivatives(c, vrs(vr["__unused__"]), 1, one(1), reals(0.0)),
    })
    # Control: order 1 of x_G at v = 2 m/s straight ahead (d x_G / dt = v = 2).
    c = f.cs_instance(setup=lambda c: (set_real(L, c, vr["v"], 2.0), L.fmi2SetInteger(c, vrs(vr["drive_mode"]), 1, (c_int * 1)(2))))
    out["order_1"] = der(c, "x_G", 1)
    L.fmi2FreeInstance(c)
    c = f.instantiate()
    f.to_continuous_time(c)
    out["on_model_exchange"] = der(c, "x_G", 1)[0]
    L.fmi2FreeInstance(c)
    return out


def case_cs_model_exchange_functions(f, vr):
    """Model Exchange functions on a Co-Simulation instance: each an error, never a crash."""
    L = f.lib
    nine = lambda: reals(*[0.0] * 9)
    functions = {
        "set_time": lambda c: L.fmi2SetTime(c, 0.0),
        "get_derivatives": lambda c: L.fmi2GetDerivatives(c, nine(), 9),
        "set_continuous_states": lambda c: L.fmi2SetContinuousStates(c, nine(), 9),
        "get_continuous_states": lambda c: L.fmi2GetContinuousStates(c, nine(), 9),
        "get_nominals": lambda c: L.fmi2GetNominalsOfContinuousStates(c, nine(), 9),
        "get_event_indicators": lambda c: L.fmi2GetEventIndicators(c, None, 0),
        "enter_event_mode": lambda c: L.fmi2EnterEventMode(c),
        "new_discrete_states": lambda c: L.fmi2NewDiscreteStates(c, byref(fmi2EventInfo())),
        "enter_continuous_time_mode": lambda c: L.fmi2EnterContinuousTimeMode(c),
        "completed_integrator_step": lambda c: L.fmi2CompletedIntegratorStep(
            c, 1, byref(c_int(0)), byref(c_int(0))),
    }

    def instantiated():
        return f.instantiate(fmu_type=CO_SIMULATION)

    def initialization_mode():
        c = f.instantiate(fmu_type=CO_SIMULATION)
        assert L.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
        assert L.fmi2EnterInitializationMode(c) == OK
        return c

    def step_complete():
        c = f.cs_instance()
        assert L.fmi2DoStep(c, 0.0, 0.01, 1) == OK
        return c

    def step_failed():
        c = f.cs_instance()
        assert set_real(L, c, vr["F_A"], -1e4) == OK
        assert L.fmi2DoStep(c, 0.0, 0.1, 1) == DISCARD
        return c

    def terminated():
        c = step_complete()
        assert L.fmi2Terminate(c) == OK
        return c

    out = {}
    for state, make in [("instantiated", instantiated), ("initialization_mode", initialization_mode),
                        ("step_complete", step_complete), ("step_failed", step_failed),
                        ("terminated", terminated)]:
        for name, call in functions.items():
            c = make()
            out[f"{state}:{name}"] = call(c)
            L.fmi2FreeInstance(c)
    return out


def case_cs_temperatures(f, vr):
    L = f.lib
    out = {}
    for name in ("T_A", "T_B"):
        for value in (0.0, -5.0):
            key = f"{name}={value:g}"
            c = f.cs_instance()
            out[f"step_complete:{key}"], out[f"msgs_step_complete:{key}"] = logged(
                lambda: set_real(L, c, vr[name], value))
            L.fmi2FreeInstance(c)
            # Before initialization: refused at once, or at fmi2ExitInitializationMode.
            c = f.instantiate(fmu_type=CO_SIMULATION)
            out[f"instantiated:{key}"] = set_real(L, c, vr[name], value)
            if out[f"instantiated:{key}"] == OK:
                assert L.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
                assert L.fmi2EnterInitializationMode(c) == OK
                out[f"instantiated_exit_init:{key}"] = L.fmi2ExitInitializationMode(c)
            L.fmi2FreeInstance(c)
            c = f.instantiate()
            f.to_continuous_time(c)
            out[f"continuous_time:{key}"] = set_real(L, c, vr[name], value)
            L.fmi2FreeInstance(c)
    # Control: the coldest and the hottest temperature of the declared range (200 .. 500 K)
    # and a hot one are accepted, and a step runs; just outside the range they are refused.
    c = f.cs_instance()
    out["T_A=500"] = set_real(L, c, vr["T_A"], 500.0)
    out["T_A=500.0001"] = set_real(L, c, vr["T_A"], 500.0001)
    L.fmi2FreeInstance(c)
    c = f.cs_instance()
    out["T_A=200"] = set_real(L, c, vr["T_A"], 200.0)
    out["T_B=360"] = set_real(L, c, vr["T_B"], 360.0)
    out["step_with_physical_temperatures"] = L.fmi2DoStep(c, 0.0, 0.01, 1)
    L.fmi2FreeInstance(c)
    return out


def case_cs_parameters(f, vr):
    L = f.lib
    out = {}
    for value in (0.0, -1.0, 1e300):
        for kind, fmu_type in (("cs", CO_SIMULATION), ("me", MODEL_EXCHANGE)):
            key = f"{kind}:L2_0={value:g}"
            c = f.instantiate(fmu_type=fmu_type)
            n = len(messages)
            res = {"set": set_real(L, c, vr["L2_0"], value)}
            if res["set"] == OK:
                assert L.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
                res["enter_init"] = L.fmi2EnterInitializationMode(c)
                if res["enter_init"] == OK:
                    res["exit_init"] = L.fmi2ExitInitializationMode(c)
                    if res["exit_init"] <= WARNING:
                        # Must not happen: then at least no non-finite value with fmi2OK.
                        res["get_E_pot"] = get_real(L, c, vr["E_pot"])
            res["messages"] = [m["message"] for m in messages[n:]]
            out[key] = res
            L.fmi2FreeInstance(c)
    # Control: a valid L2_0 initializes.
    c = f.instantiate(fmu_type=CO_SIMULATION)
    out["cs:L2_0=0.11"] = set_real(L, c, vr["L2_0"], 0.11)
    assert L.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
    assert L.fmi2EnterInitializationMode(c) == OK
    out["cs:L2_0=0.11:exit_init"] = L.fmi2ExitInitializationMode(c)
    L.fmi2FreeInstance(c)
    return out


def fnv1a_32(data):
    h = 0x811C9DC5
    for b in data:
        h ^= b
        h = (h * 0x01000193) & 0xFFFFFFFF
    return h


def case_cs_state_blob(f, vr):
    """Serialized FMU states with a correct checksum but invalid values (src/fmi2/fmu_state.rs:
    magic | version u32 | size u64 | GUID | interface u8 | mode u32 | time f64 | tolerance
    flag u8 + f64 | stopTime flag u8 + f64 | x, u, du | last successful time f64 | terminated
    u8 | continuation u8 | t_int f64 | x_int | h_next f64 | ... | FNV-1a 32-bit checksum)."""
    import struct

    L = f.lib
    out = {}
    c = f.cs_instance(tolerance=1e-6, stop_time=10.0)
    assert L.fmi2DoStep(c, 0.0, 0.01, 1) == OK
    state = c_void_p()
    assert L.fmi2GetFMUstate(c, byref(state)) == OK
    size = c_size_t()
    assert L.fmi2SerializedFMUstateSize(c, state, byref(size)) == OK
    buf = (ctypes.c_char * size.value)()
    assert L.fmi2SerializeFMUstate(c, state, buf, size.value) == OK
    L.fmi2FreeFMUstate(c, byref(state))
    L.fmi2FreeInstance(c)
    blob = bytes(buf)
    out["checksum_ok"] = struct.unpack_from("<I", blob, len(blob) - 4)[0] == fnv1a_32(blob[:-4])
    g = blob.find(f.guid)
    assert g > 0, "the GUID is not in the serialized state"
    at_time = g + len(f.guid) + 1 + 4
    at_tol = at_time + 8
    at_stop = at_tol + 9
    # Sizes of the vectors in the blob: the states (one der(...) each) and the 7 inputs.
    nx = sum(1 for name in vr if name.startswith("der("))
    nu = len(("T_A", "T_B", "tau_A", "tau_B", "F_A", "F_B", "v_ref"))
    at_h_next = at_stop + 9 + 8 * (nx + 2 * nu) + 8 + 2 + 8 + 8 * nx
    out["layout"] = {
        "interface": blob[g + len(f.guid)],
        "time": struct.unpack_from("<d", blob, at_time)[0],
        "tolerance": (blob[at_tol], struct.unpack_from("<d", blob, at_tol + 1)[0]),
        "stop_time": (blob[at_stop], struct.unpack_from("<d", blob, at_stop + 1)[0]),
        "h_next": struct.unpack_from("<d", blob, at_h_next)[0],
    }

    def patched(offset, value, fix_checksum=True):
        b = bytearray(blob)
        struct.pack_into("<d", b, offset, value)
        if fix_checksum:
            struct.pack_into("<I", b, len(b) - 4, fnv1a_32(bytes(b[:-4])))
        return bytes(b)

    def restore(data, then_step=False):
        c = f.cs_instance(tolerance=1e-6, stop_time=10.0)
        arr = (ctypes.c_char * len(data)).from_buffer_copy(data)
        st = c_void_p()
        res = [L.fmi2DeSerializeFMUstate(c, arr, len(data), byref(st))]
        if res[0] == OK:
            res.append(L.fmi2SetFMUstate(c, st))
            if then_step and res[-1] == OK:
                res.append(L.fmi2DoStep(c, 0.01, 0.01, 1))
            L.fmi2FreeFMUstate(c, byref(st))
        L.fmi2FreeInstance(c)
        return res

    def restore_into_model_exchange(data):
        c = f.instantiate()
        f.to_continuous_time(c)
        arr = (ctypes.c_char * len(data)).from_buffer_copy(data)
        st = c_void_p()
        res = [L.fmi2DeSerializeFMUstate(c, arr, len(data), byref(st))]
        if res[0] == OK:
            res.append(L.fmi2SetFMUstate(c, st))
            L.fmi2FreeFMUstate(c, byref(st))
        L.fmi2FreeInstance(c)
        return res

    out["unchanged"] = restore(blob, then_step=True)
    # Controls: valid values, re-checksummed, are accepted (so the refusals below are about
    # the values, not about the patching).
    out["tolerance_1e-7"] = restore(patched(at_tol + 1, 1e-7), then_step=True)
    out["stop_time_20"] = restore(patched(at_stop + 1, 20.0), then_step=True)
    out["tolerance_nan_old_checksum"] = restore(patched(at_tol + 1, math.nan, fix_checksum=False))
    for key, (offset, value) in {
        "tolerance_nan": (at_tol + 1, math.nan),
        "tolerance_minus_1": (at_tol + 1, -1.0),
        "tolerance_inf": (at_tol + 1, math.inf),
        "tolerance_0": (at_tol + 1, 0.0),
        "stop_time_nan": (at_stop + 1, math.nan),
        "stop_time_minus_1": (at_stop + 1, -1.0),
        "stop_time_inf": (at_stop + 1, math.inf),
        "time_nan": (at_time, math.nan),
        "h_next_nan": (at_h_next, math.nan),
        "h_next_0": (at_h_next, 0.0),
    }.items():
        out[key] = restore(patched(offset, value))
    out["cs_blob_into_model_exchange"] = restore_into_model_exchange(blob)
    return out


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    case, path, guid, uri, vr_json = sys.argv[1:6]
    f = Fmu(path, guid, uri)
    result = CASES[case](f, json.loads(vr_json))
    print(json.dumps({"result": result, "messages": messages}))


if __name__ == "__main__":
    main()
