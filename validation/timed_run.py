"""Runs a study's command the way every study script shows it: echoed ("+ command"), run to
its end (an error if it fails), and followed by the wall time it took."""

import os
import subprocess
import time


def timed_run(command, env=None):
    """Echoes and runs `command` (a list), then prints its wall time; returns its wall time and
    the CPU time of the processes it ran, in s ({"wall_s", "cpu_s"}). `env`: the
    environment (this process's by default). CalledProcessError when it fails."""
    print("+", " ".join(command), flush=True)
    start, cpu = time.time(), os.times()
    subprocess.run(command, check=True, env=env)
    end = os.times()
    wall_s = time.time() - start
    print(f"  {wall_s:.0f} s", flush=True)
    return {"wall_s": wall_s,
            "cpu_s": (end.children_user + end.children_system)
            - (cpu.children_user + cpu.children_system)}
