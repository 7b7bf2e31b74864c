"""What the report header states about where and how it was measured."""
from __future__ import annotations

import os
import platform
from dataclasses import dataclass
from datetime import datetime


@dataclass(frozen=True)
class MachineInfo:
    cpu_model: str
    cores: int
    system: str
    gl_renderer: str
    gl_version: str
    date: str
    command: str


def cpu_model(cpuinfo: str = "/proc/cpuinfo") -> str:
    """The first 'model name' of /proc/cpuinfo, else what platform knows."""
    try:
        with open(cpuinfo, encoding="utf-8", errors="replace") as f:
            for line in f:
                key, _, value = line.partition(":")
                if key.strip() == "model name" and value.strip():
                    return value.strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown CPU"


def usable_cores() -> int:
    """Cores this process may run on (the affinity mask where there is one)."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def machine_info(gl_renderer: str, gl_version: str, command: str) -> MachineInfo:
    return MachineInfo(cpu_model(), usable_cores(), f"{platform.system()} {platform.release()}",
                       gl_renderer, gl_version, datetime.now().astimezone().isoformat(timespec="seconds"),
                       command)
