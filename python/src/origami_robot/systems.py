"""Running the packaged SSP archives in fmpy's SSP master."""

import xml.etree.ElementTree as ET
import zipfile

import numpy as np

from .files import ssp_path

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
OMS = "{https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd}"
# The communication step when an archive names none [s].
DEFAULT_STEP = 0.01


def experiment(name: str) -> tuple[float, float]:
    """(stop time, communication step) [s] the archive `name` declares: its DefaultExperiment
    and its fixed-step master annotation."""
    with zipfile.ZipFile(ssp_path(name)) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    stop = float(root.find(f"{SSD}DefaultExperiment").get("stopTime"))
    fixed = root.find(f".//{OMS}FixedStepMaster")
    step = float(fixed.get("stepSize")) if fixed is not None else DEFAULT_STEP
    return stop, step


def bindings(name: str):
    """The archive's parameter bindings (its .ssv files) as fmpy's `parameter_set`, names
    `component.variable`. fmpy's simulate_ssp reads none of them itself; the archives' FMUs
    already start from these values, and passing them keeps a user's own set beside them."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    params = []
    for component in read_ssd(str(ssp_path(name))).system.elements:
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    value = p.value
                    if p.type == "Boolean":  # fmpy tests `value != 0.0`
                        value = 1.0 if value in ("true", "1") else 0.0
                    params.append(Parameter(name=f"{component.name}.{p.name}", type=p.type, value=value))
    return ParameterSet(parameters=params)


def simulate_system(name: str, stop_time: float | None = None, step_size: float | None = None,
                    **fmpy_kwargs) -> np.ndarray:
    """Run the packaged archive `name` in fmpy's SSP master (Co-Simulation, fixed step), with
    the archive's parameter bindings applied, its stop time and its communication step unless
    given. Other keywords go to `fmpy.ssp.simulation.simulate_ssp` (a `parameter_set` given
    there is applied after the archive's, so its values win).

    Returns fmpy's structured array: `time` and one column per connector (the system's by
    their name, `x_G`; the components' as `robot.R_A`). fmpy labels the values reached at the
    end of a step with the step's start; here `time` is moved to the end of each step, the
    instant the values belong to.
    """
    from fmpy.ssp.ssd import ParameterSet
    from fmpy.ssp.simulation import simulate_ssp

    stop, step = experiment(name)
    stop = stop if stop_time is None else float(stop_time)
    step = step if step_size is None else float(step_size)
    if not (np.isfinite(stop) and stop > 0 and np.isfinite(step) and 0 < step <= stop):
        raise ValueError(f"need 0 < step_size <= stop_time, got step_size = {step!r}, stop_time = {stop!r}")
    own = bindings(name)
    extra = fmpy_kwargs.pop("parameter_set", None)
    if extra is not None:
        own = ParameterSet(parameters=list(own.parameters) + list(extra.parameters))
    result = simulate_ssp(str(ssp_path(name)), stop_time=stop, step_size=step, parameter_set=own, **fmpy_kwargs)
    result["time"] += step
    return result
