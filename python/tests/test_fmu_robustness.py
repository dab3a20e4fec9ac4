"""The FMU's C functions called as a careless importer would: out of order, with null and
out-of-range arguments, and a thousand times over. Each answers fmi2Error (3) with a logged
reason, or NULL from fmi2Instantiate; nothing crashes, and nothing leaks."""

from __future__ import annotations

import ctypes
import os
import pathlib
import re
import zipfile

import pytest

import halfcar

from conftest import ROOT

OK, ERROR = 0, 3
CO_SIMULATION, MODEL_EXCHANGE = 1, 0

LOGGER = ctypes.CFUNCTYPE(
    None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p
)


class Callbacks(ctypes.Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", ctypes.c_void_p),
        ("freeMemory", ctypes.c_void_p),
        ("stepFinished", ctypes.c_void_p),
        ("componentEnvironment", ctypes.c_void_p),
    ]


class Unit:
    """The FMU unpacked, its binary loaded, its messages collected."""

    def __init__(self, folder: pathlib.Path) -> None:
        self.lib = ctypes.CDLL(os.fspath(folder / "binaries" / "linux64" / "halfcar.so"))
        self.resources = (folder / "resources").as_uri().encode()
        description = (folder / "modelDescription.xml").read_text()
        self.guid = description.split('guid="', 1)[1].split('"', 1)[0].encode()
        self.references = {
            name: int(vr) for name, vr in re.findall(r'name="([^"]+)" valueReference="(\d+)"', description)
        }
        self.messages: list = []
        self.logger = LOGGER(lambda env, name, status, category, message: self.messages.append((status, message.decode())))
        self.callbacks = Callbacks(self.logger, None, None, None, None)
        lib = self.lib
        lib.fmi2Instantiate.restype = ctypes.c_void_p
        lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                                        ctypes.POINTER(Callbacks), ctypes.c_int, ctypes.c_int]
        for name in ["fmi2FreeInstance", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
                     "fmi2Terminate", "fmi2Reset", "fmi2EnterEventMode", "fmi2EnterContinuousTimeMode"]:
            getattr(lib, name).argtypes = [ctypes.c_void_p]
        lib.fmi2DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        lib.fmi2SetupExperiment.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.c_double,
                                            ctypes.c_int, ctypes.c_double]
        for name in ["fmi2GetReal", "fmi2SetReal"]:
            getattr(lib, name).argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
        for name in ["fmi2GetContinuousStates", "fmi2GetDerivatives", "fmi2SetContinuousStates"]:
            getattr(lib, name).argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t]
        lib.fmi2SetTime.argtypes = [ctypes.c_void_p, ctypes.c_double]
        lib.fmi2NewDiscreteStates.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
        lib.fmi2GetFMUstate.argtypes = [ctypes.c_void_p, ctypes.c_void_p]

    def instantiate(self, kind: int = CO_SIMULATION, guid: bytes | None = None, resources: bytes | None = None):
        return self.lib.fmi2Instantiate(
            b"robust", kind, self.guid if guid is None else guid,
            self.resources if resources is None else resources,
            ctypes.byref(self.callbacks), 0, 0,
        )


@pytest.fixture(scope="module")
def unit(tmp_path_factory: pytest.TempPathFactory) -> Unit:
    folder = tmp_path_factory.mktemp("robust")
    path = folder / "halfcar.fmu"
    halfcar.fmu(ROOT / "configs" / "fmu.yaml", path)
    unpacked = folder / "unpacked dir"  # a space, to be decoded from the resource URI
    zipfile.ZipFile(path).extractall(unpacked)
    return Unit(unpacked)


def reals(*values: float):
    return (ctypes.c_double * len(values))(*values)


def refs(*values: int):
    return (ctypes.c_uint * len(values))(*values)


def test_a_null_freed_or_unknown_component_is_an_error(unit: Unit) -> None:
    lib = unit.lib
    assert lib.fmi2EnterInitializationMode(None) == ERROR
    assert lib.fmi2DoStep(None, 0.0, 1e-4, 0) == ERROR
    assert lib.fmi2EnterInitializationMode(0xDEADBEEF) == ERROR
    c = unit.instantiate()
    assert c
    lib.fmi2FreeInstance(c)
    lib.fmi2FreeInstance(c)  # twice: ignored
    lib.fmi2FreeInstance(None)
    assert lib.fmi2EnterInitializationMode(c) == ERROR


def test_instantiation_refuses_a_wrong_guid_missing_resources_and_a_bad_kind(unit: Unit) -> None:
    unit.messages.clear()
    assert not unit.instantiate(guid=b"{not-this-one}")
    assert any("fmuGUID" in m for _, m in unit.messages)
    assert not unit.instantiate(resources=b"file:///nowhere/at/all")
    assert not unit.lib.fmi2Instantiate(b"x", CO_SIMULATION, unit.guid, None, None, 0, 0)
    assert not unit.instantiate(kind=7)
    assert all(status == ERROR for status, _ in unit.messages)


def test_calls_out_of_order_and_bad_arguments_are_errors(unit: Unit) -> None:
    lib = unit.lib
    c = unit.instantiate()
    unit.messages.clear()
    assert lib.fmi2DoStep(c, 0.0, 1e-4, 0) == ERROR  # before initialisation
    assert lib.fmi2ExitInitializationMode(c) == ERROR  # before entering it
    assert lib.fmi2EnterEventMode(c) == ERROR  # not model exchange
    value = reals(0.0)
    assert lib.fmi2GetReal(c, refs(0), 1, value) == ERROR  # outputs wait for initialisation
    assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
    assert lib.fmi2EnterInitializationMode(c) == OK
    assert lib.fmi2ExitInitializationMode(c) == OK
    assert lib.fmi2GetReal(c, refs(10**6), 1, value) == ERROR  # no such variable
    assert lib.fmi2GetReal(c, None, 1, value) == ERROR
    assert lib.fmi2GetReal(c, refs(0), 1, None) == ERROR
    assert lib.fmi2GetReal(c, None, 2**40, None) == ERROR  # absurd count, nulls: refused unread
    assert lib.fmi2GetReal(c, None, 0, None) == OK  # nothing asked, nothing read
    assert lib.fmi2SetReal(c, refs(unit.references["a_seat_m_s2"]), 1, reals(1.0)) == ERROR  # an output
    force = refs(unit.references["front_force_n"])
    assert lib.fmi2SetReal(c, force, 1, reals(float("nan"))) == ERROR  # not finite
    assert lib.fmi2SetReal(c, force, 1, reals(250.0)) == OK
    assert lib.fmi2DoStep(c, 0.0, -1e-4, 0) == ERROR
    assert lib.fmi2DoStep(c, 3.0, 1e-4, 0) == ERROR  # a gap in time
    assert lib.fmi2GetFMUstate(c, ctypes.byref(ctypes.c_void_p())) == ERROR
    assert lib.fmi2GetContinuousStates(c, reals(*[0.0] * 14), 14) == ERROR  # not model exchange
    assert lib.fmi2DoStep(c, 0.0, 1e-4, 0) == OK
    assert lib.fmi2Terminate(c) == OK
    assert lib.fmi2DoStep(c, 1e-4, 1e-4, 0) == ERROR  # after termination
    assert lib.fmi2Reset(c) == OK
    assert lib.fmi2EnterInitializationMode(c) == OK  # as new
    lib.fmi2FreeInstance(c)
    assert unit.messages and all(status == ERROR for status, _ in unit.messages)
    assert any("value reference 1000000" in m for _, m in unit.messages), unit.messages


def test_model_exchange_checks_its_state_vector(unit: Unit) -> None:
    lib = unit.lib
    c = unit.instantiate(kind=MODEL_EXCHANGE)
    assert lib.fmi2EnterInitializationMode(c) == OK
    assert lib.fmi2ExitInitializationMode(c) == OK
    assert lib.fmi2NewDiscreteStates(c, None) == ERROR
    assert lib.fmi2EnterContinuousTimeMode(c) == OK
    x = reals(*[0.0] * 14)
    assert lib.fmi2GetContinuousStates(c, x, 14) == OK
    assert lib.fmi2GetContinuousStates(c, x, 13) == ERROR
    assert lib.fmi2SetContinuousStates(c, None, 14) == ERROR
    bad = reals(*([float("inf")] + [0.0] * 13))
    assert lib.fmi2SetContinuousStates(c, bad, 14) == ERROR
    assert lib.fmi2SetTime(c, 0.5) == OK
    dx = reals(*[0.0] * 14)
    assert lib.fmi2GetDerivatives(c, dx, 14) == OK
    assert lib.fmi2DoStep(c, 0.0, 1e-4, 0) == ERROR  # not co-simulation
    lib.fmi2FreeInstance(c)


def resident_kib() -> int:
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") // 1024


def test_a_thousand_instances_come_and_go_without_a_leak(unit: Unit) -> None:
    lib = unit.lib

    def cycle() -> None:
        c = unit.instantiate()
        assert c
        assert lib.fmi2EnterInitializationMode(c) == OK
        assert lib.fmi2ExitInitializationMode(c) == OK
        assert lib.fmi2DoStep(c, 0.0, 1e-3, 0) == OK
        lib.fmi2FreeInstance(c)

    for _ in range(50):  # the allocator's and the loader's first growth
        cycle()
    before = resident_kib()
    for _ in range(1000):
        cycle()
    grown = resident_kib() - before
    # An instance holds its configuration and road (tens of kilobytes): a leak of one per cycle
    # would add tens of megabytes.
    assert grown < 4096, f"the resident set grew by {grown} KiB over 1000 cycles"
