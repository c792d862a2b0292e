"""Ctrl-C during maic.run: KeyboardInterrupt, once the running node has returned and the finished
ones are saved (results.h5 with status "cancelled"), as `maic run` does on its first Ctrl-C."""

import os
import signal
import threading
import time
import unittest

import maic
from support import HERE, Case, fresh


def interrupt_when_running(out, stop):
    """SIGINT to this process 1 s after the run has locked its output folder (the nodes have
    started then, however slow the machine is at loading the plugins)."""
    deadline = time.monotonic() + 20
    while not (out / ".maic-lock").exists() and time.monotonic() < deadline:
        if stop.wait(0.05):
            return
    if not stop.wait(1.0):
        os.kill(os.getpid(), signal.SIGINT)


class Interrupt(Case):
    def test_ctrl_c_cancels_the_run_and_keeps_what_finished(self):
        out = fresh("interrupt")
        stop = threading.Event()
        sender = threading.Thread(target=interrupt_when_running, args=(out, stop))
        start = time.monotonic()
        sender.start()
        try:
            with self.assertRaises(KeyboardInterrupt):
                maic.run(HERE / "interrupt.yaml", out, jobs=2, threads=2, no_cache=True,
                         quiet=True)
        finally:
            stop.set()
            sender.join()
        self.assertLess(time.monotonic() - start, 20)  # the DEM node would run for minutes
        res = maic.Results(out)
        self.assertEqual(res.status, "cancelled")
        status = {row["node"]: row["status"] for row in res.provenance["nodes"]}
        self.assertEqual(status, {"log": "ran", "device": "cancelled"})
        self.assertEqual(res.nodes(), ["log"])


if __name__ == "__main__":
    unittest.main()
