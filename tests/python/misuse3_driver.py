"""Calls an FMI 3.0 shared library of this project through ctypes in ways the FMI 3.0
standard forbids (wrong instantiation token, wrong call order, NULL pointers, NaN, corrupted
FMU-state blobs) and prints what came back as one JSON line on stdout.

Run by test_fmi3.py in a subprocess per case, so that a crash (a segfault, an abort from a
Rust panic crossing the C ABI) fails that test instead of killing pytest:

    python misuse3_driver.py CASE SHARED_LIBRARY TOKEN RESOURCE_DIR VR_JSON
"""

import ctypes
import json
import sys
from ctypes import (CFUNCTYPE, POINTER, byref, c_bool, c_char_p, c_double, c_int, c_size_t,
                    c_uint32, c_uint8, c_void_p)

OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4

messages = []

LOGGER = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)


def _logger(env, status, category, message):
    messages.append({
        "status": status,
        "category": (category or b"").decode(errors="replace"),
        "message": (message or b"").decode(errors="replace"),
    })


_log = LOGGER(_logger)


class Fmu:
    def __init__(self, path, token, resources):
        self.lib = L = ctypes.CDLL(path)
        self.token = token.encode()
        self.resources = resources.encode()
        L.fmi3InstantiateModelExchange.restype = c_void_p
        L.fmi3InstantiateModelExchange.argtypes = [c_char_p, c_char_p, c_char_p, c_bool, c_bool,
                                                   c_void_p, LOGGER]
        L.fmi3InstantiateCoSimulation.restype = c_void_p
        L.fmi3InstantiateCoSimulation.argtypes = [c_char_p, c_char_p, c_char_p, c_bool, c_bool,
                                                  c_bool, c_bool, c_void_p, c_size_t, c_void_p,
                                                  LOGGER, c_void_p]
        L.fmi3FreeInstance.restype = None
        L.fmi3FreeInstance.argtypes = [c_void_p]
        L.fmi3EnterInitializationMode.argtypes = [c_void_p, c_bool, c_double, c_double, c_bool,
                                                  c_double]
        for name in ("fmi3ExitInitializationMode", "fmi3EnterContinuousTimeMode",
                     "fmi3EnterEventMode", "fmi3Terminate", "fmi3Reset", "fmi3EnterStepMode"):
            getattr(L, name).argtypes = [c_void_p]
        L.fmi3SetTime.argtypes = [c_void_p, c_double]
        for name in ("fmi3GetFloat64", "fmi3SetFloat64", "fmi3GetInt32", "fmi3SetInt32",
                     "fmi3GetInt64", "fmi3SetInt64", "fmi3GetBoolean"):
            getattr(L, name).argtypes = [c_void_p, c_void_p, c_size_t, c_void_p, c_size_t]
        for name in ("fmi3SetContinuousStates", "fmi3GetContinuousStates",
                     "fmi3GetContinuousStateDerivatives", "fmi3GetEventIndicators",
                     "fmi3GetNominalsOfContinuousStates"):
            getattr(L, name).argtypes = [c_void_p, c_void_p, c_size_t]
        L.fmi3DoStep.argtypes = [c_void_p, c_double, c_double, c_bool, c_void_p, c_void_p,
                                 c_void_p, c_void_p]
        L.fmi3UpdateDiscreteStates.argtypes = [c_void_p] + [c_void_p] * 6
        L.fmi3CompletedIntegratorStep.argtypes = [c_void_p, c_bool, c_void_p, c_void_p]
        L.fmi3GetFMUState.argtypes = [c_void_p, c_void_p]
        L.fmi3SetFMUState.argtypes = [c_void_p, c_void_p]
        L.fmi3FreeFMUState.argtypes = [c_void_p, c_void_p]
        L.fmi3SerializedFMUStateSize.argtypes = [c_void_p, c_void_p, POINTER(c_size_t)]
        L.fmi3SerializeFMUState.argtypes = [c_void_p, c_void_p, c_void_p, c_size_t]
        L.fmi3DeserializeFMUState.argtypes = [c_void_p, c_void_p, c_size_t, c_void_p]
        for name in ("fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative"):
            getattr(L, name).argtypes = [c_void_p, c_void_p, c_size_t, c_void_p, c_size_t,
                                         c_void_p, c_size_t, c_void_p, c_size_t]

    def me(self, name=b"misuse3", token=None, logging_on=True):
        return self.lib.fmi3InstantiateModelExchange(
            name, self.token if token is None else token, self.resources, False, logging_on,
            None, _log)

    def cs(self, name=b"misuse3-cs", token=None, event_mode=False, early=False):
        return self.lib.fmi3InstantiateCoSimulation(
            name, self.token if token is None else token, self.resources, False, True,
            event_mode, early, None, 0, None, _log, None)

    def initialized(self, c, stop=None):
        L = self.lib
        assert L.fmi3EnterInitializationMode(c, False, 0.0, 0.0, stop is not None, stop or 0.0) == OK
        assert L.fmi3ExitInitializationMode(c) == OK
        return c


def reals(*v):
    return (c_double * len(v))(*v)


def vrs(*v):
    return (c_uint32 * len(v))(*v)


def logged(call):
    """(status, messages logged during the call) of call()."""
    n = len(messages)
    status = call()
    return status, [m["message"] for m in messages[n:]]


def do_step(L, c, t, h, outs=True):
    flags = [c_bool(), c_bool(), c_bool()]
    last = c_double()
    if not outs:
        return L.fmi3DoStep(c, t, h, False, None, None, None, None), None
    s = L.fmi3DoStep(c, t, h, False, byref(flags[0]), byref(flags[1]), byref(flags[2]), byref(last))
    return s, last.value


def case_wrong_token(f, vr):
    r = {}
    r["right_token_not_null"] = bool(f.me())
    r["wrong_token_is_null"] = not f.me(token=b"{00000000-0000-0000-0000-000000000000}")
    r["wrong_token_logged"] = any("wrong instantiationToken" in m["message"] for m in messages)
    r["null_token_is_null"] = not f.lib.fmi3InstantiateModelExchange(b"x", None, None, False, True, None, _log)
    r["null_name_is_null"] = not f.me(name=None)
    r["empty_name_is_null"] = not f.me(name=b"")
    r["event_mode_is_null"] = not f.cs(event_mode=True)
    r["cs_not_null"] = bool(f.cs())
    r["null_logger_wrong_token_is_null"] = not f.lib.fmi3InstantiateModelExchange(
        b"x", b"wrong", None, False, True, None, LOGGER())
    return r


def case_call_order(f, vr):
    L = f.lib
    r = {}
    # Each on a fresh instance: an fmi3Error moves an instance to Terminated.
    checks = {
        "me_set_time_in_instantiated": lambda c: L.fmi3SetTime(c, 0.0),
        "me_exit_init_in_instantiated": lambda c: L.fmi3ExitInitializationMode(c),
        "me_derivatives_in_instantiated": lambda c: L.fmi3GetContinuousStateDerivatives(c, reals(0), 1),
        "me_terminate_in_instantiated": lambda c: L.fmi3Terminate(c),
        "me_enter_ct_in_instantiated": lambda c: L.fmi3EnterContinuousTimeMode(c),
    }
    for key, check in checks.items():
        c = f.me()
        s, msgs = logged(lambda: check(c))
        r[key] = s
        r[key + "_illegal_logged"] = any("illegal call sequence" in m for m in msgs)
        # Terminated now: values can still be read, and Reset works.
        r[key + "_reset"] = L.fmi3Reset(c)
        L.fmi3FreeInstance(c)
    c = f.cs()
    r["cs_do_step_before_init"], _ = do_step(L, c, 0.0, 0.1)
    r["cs_do_step_after_error"], _ = do_step(L, c, 0.0, 0.1)
    L.fmi3FreeInstance(c)
    c = f.initialized(f.cs(), stop=1.0)
    r["cs_enter_init_twice"] = L.fmi3EnterInitializationMode(c, False, 0.0, 0.0, False, 0.0)
    L.fmi3FreeInstance(c)
    c = f.initialized(f.cs(), stop=1.0)
    r["cs_step_past_stop"], _ = do_step(L, c, 0.0, 2.0)
    r["cs_step_past_stop_logged"] = any("stopTime" in m["message"] for m in messages[-3:])
    L.fmi3FreeInstance(c)
    c = f.initialized(f.cs(), stop=1.0)
    r["cs_wrong_point"], _ = do_step(L, c, 0.5, 0.1)
    L.fmi3FreeInstance(c)
    return r


def case_null_pointers(f, vr):
    L = f.lib
    r = {}
    t = vr["T_A"]
    r["null_instance"] = L.fmi3Terminate(None)
    L.fmi3FreeInstance(None)
    checks = {
        "get_null_values": lambda c: L.fmi3GetFloat64(c, vrs(t), 1, None, 1),
        "get_null_vrs": lambda c: L.fmi3GetFloat64(c, None, 1, reals(0), 1),
        "set_null_values": lambda c: L.fmi3SetFloat64(c, vrs(t), 1, None, 1),
        "get_state_null_slot": lambda c: L.fmi3GetFMUState(c, None),
        "deserialize_null_bytes": lambda c: L.fmi3DeserializeFMUState(c, None, 10, byref(c_void_p())),
        "directional_null_seed": lambda c: L.fmi3GetDirectionalDerivative(
            c, vrs(vr["der(x)"]), 1, vrs(vr["x"]), 1, None, 1, reals(0), 1),
    }
    for key, check in checks.items():
        c = f.initialized(f.me())
        s, msgs = logged(lambda: check(c))
        r[key] = s
        r[key + "_logged"] = any("NULL" in m for m in msgs)
        L.fmi3FreeInstance(c)
    c = f.initialized(f.cs(), stop=1.0)
    r["do_step_null_outputs"], _ = do_step(L, c, 0.0, 0.1, outs=False)
    L.fmi3FreeInstance(c)
    c = f.initialized(f.me())
    r["zero_length_nulls"] = L.fmi3GetFloat64(c, None, 0, None, 0)
    r["zero_length_boolean"] = L.fmi3GetBoolean(c, None, 0, None, 0)
    L.fmi3FreeInstance(c)
    return r


def case_nan(f, vr):
    L = f.lib
    r = {}
    nan, inf = float("nan"), float("inf")
    checks = {
        "input_nan": lambda c: L.fmi3SetFloat64(c, vrs(vr["T_A"]), 1, reals(nan), 1),
        "input_inf": lambda c: L.fmi3SetFloat64(c, vrs(vr["tau_A"]), 1, reals(inf), 1),
        "states_nan": lambda c: L.fmi3SetContinuousStates(c, reals(*([nan] * 9)), 9),
        "time_nan": lambda c: L.fmi3SetTime(c, nan),
    }
    for key, check in checks.items():
        c = f.initialized(f.me())
        assert L.fmi3EnterContinuousTimeMode(c) == OK
        s, msgs = logged(lambda: check(c))
        r[key] = s
        r[key + "_logged"] = any("finite" in m for m in msgs)
        L.fmi3FreeInstance(c)
    for key, (t, h) in {"step_nan": (0.0, nan), "step_negative": (0.0, -0.1),
                        "point_nan": (nan, 0.1)}.items():
        c = f.initialized(f.cs(), stop=1.0)
        s, _ = do_step(L, c, t, h)
        r[key] = s
        L.fmi3FreeInstance(c)
    # A state outside the model's domain: never fmi3OK with a non-finite value.
    c = f.initialized(f.me())
    L.fmi3EnterContinuousTimeMode(c)
    x = (c_double * 9)()
    L.fmi3GetContinuousStates(c, x, 9)
    x[3] = 10.0  # R_A far outside (R_closed, R_open)
    L.fmi3SetContinuousStates(c, x, 9)
    dx = (c_double * 9)()
    s = L.fmi3GetContinuousStateDerivatives(c, dx, 9)
    r["out_of_domain"] = s
    r["out_of_domain_all_finite_if_ok"] = s != OK or all(v == v and abs(v) != inf for v in dx)
    L.fmi3FreeInstance(c)
    return r


def serialize(L, c):
    s = c_void_p()
    assert L.fmi3GetFMUState(c, byref(s)) == OK
    n = c_size_t()
    assert L.fmi3SerializedFMUStateSize(c, s, byref(n)) == OK
    buf = (c_uint8 * n.value)()
    assert L.fmi3SerializeFMUState(c, s, buf, n.value) == OK
    return bytes(buf)


def fnv1a_32(data):
    h = 0x811C9DC5
    for b in data:
        h ^= b
        h = (h * 0x01000193) & 0xFFFFFFFF
    return h


def case_corrupted_blob(f, vr):
    L = f.lib
    r = {}
    c = f.initialized(f.cs(), stop=1.0)
    do_step(L, c, 0.0, 0.1)
    blob = serialize(L, c)
    r["magic"] = blob[:8].decode()

    def restore(data):
        buf = (c_uint8 * len(data)).from_buffer_copy(data) if data else None
        s = c_void_p()
        status, msgs = logged(lambda: L.fmi3DeserializeFMUState(c, buf, len(data), byref(s)))
        return status, msgs

    r["good"], _ = restore(blob)
    flipped = bytearray(blob)
    flipped[len(blob) // 2] ^= 0x10
    r["flipped"], m = restore(bytes(flipped))
    r["flipped_msg"] = m
    r["truncated"], m = restore(blob[:-9])
    r["truncated_msg"] = m
    r["empty"], m = restore(b"")
    fmi2 = bytearray(blob)
    fmi2[:8] = b"RSFMI2ST"
    body = bytes(fmi2[:-4])
    fmi2[-4:] = fnv1a_32(body).to_bytes(4, "little")
    r["fmi2_magic"], m = restore(bytes(fmi2))
    r["fmi2_magic_msg"] = m
    r["garbage"], m = restore(b"x" * 200)
    r["garbage_msg"] = m
    # A blob with a valid checksum but a NaN time is refused by its values.
    nan_time = bytearray(blob)
    off = 8 + 4 + 8 + len(f.token) + 1 + 4
    nan_time[off:off + 8] = (0x7FF8000000000000).to_bytes(8, "little")
    nan_time[-4:] = fnv1a_32(bytes(nan_time[:-4])).to_bytes(4, "little")
    r["nan_time"], m = restore(bytes(nan_time))
    r["nan_time_msg"] = m
    # Model Exchange instance: a Co-Simulation blob is refused.
    me = f.initialized(f.me())
    buf = (c_uint8 * len(blob)).from_buffer_copy(blob)
    s = c_void_p()
    r["into_me"], m = logged(lambda: L.fmi3DeserializeFMUState(me, buf, len(blob), byref(s)))
    r["into_me_msg"] = m
    L.fmi3FreeInstance(me)
    L.fmi3FreeInstance(c)
    return r


def case_many_instances(f, vr):
    L = f.lib
    n = 0
    for _ in range(500):
        a = f.me()
        b = f.cs()
        n += bool(a) + bool(b)
        L.fmi3FreeInstance(a)
        L.fmi3FreeInstance(b)
    return {"instantiated": n}


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    case, path, token, resources, vr_json = sys.argv[1:6]
    f = Fmu(path, token, resources)
    result = CASES[case](f, json.loads(vr_json))
    print(json.dumps({"result": result, "messages": messages}))


if __name__ == "__main__":
    main()
