"""Shared fixtures: the packaged FMUs and the thesis's reference numbers."""

import json
from pathlib import Path

import pytest
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

REPOSITORY = Path(__file__).resolve().parents[2]
THESIS_TARGETS = REPOSITORY.parent / "shared" / "reference" / "thesis-targets.json"


@pytest.fixture(scope="session")
def vibration_fmu():
    path = REPOSITORY / "fmu" / "HumanSeatVibration.fmu"
    assert path.exists(), f"{path} is missing: run `cargo run --release -- export` first"
    return str(path)


@pytest.fixture(scope="session")
def thesis():
    assert THESIS_TARGETS.exists(), f"{THESIS_TARGETS} is missing (shared/ is expected beside the repository)"
    return json.loads(THESIS_TARGETS.read_text())


def logged_slave(fmu, model_identifier):
    """An instantiated FMPy slave of `fmu`, its value references by name, and
    the list its log messages go to."""
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    messages = []

    def logger(component, instance_name, status, category, message):
        messages.append(message.decode())

    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier=model_identifier)
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    slave.instantiate(callbacks=callbacks)
    slave._keep = callbacks  # the C side holds the callbacks
    return slave, vr, messages
