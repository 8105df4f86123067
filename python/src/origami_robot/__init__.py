"""The origami-wheel robot of Fonseca & Savi (2020) as FMUs, with its SMA heater, steering
controller, terrain and current profile, and the SSP archives that couple them.

    import origami_robot as o
    o.fmu_path()                               # the robot, FMI 2.0 (ME and CS)
    o.fmu_path("SmaHeater", fmi_version="3.0")
    r = o.simulate_system("ClosedLoopSquare", stop_time=20)
    o.plot(r, "square.png")
"""

from importlib.metadata import PackageNotFoundError, version

from .files import fmu_names, fmu_path, ssp_path, system_names
from .plotting import plot
from .systems import simulate_system

try:
    __version__ = version("origami_robot")
except PackageNotFoundError:  # imported from the source tree
    __version__ = "0+unknown"

__all__ = ["fmu_names", "fmu_path", "plot", "simulate_system", "ssp_path", "system_names"]
