"""Ctrl-C during maic.run: KeyboardInterrupt, once the running node has returned and the finished
ones are saved (results.h5 with status "cancelled"), as `maic run` does on its first Ctrl-C."""

import os
import signal
import threading
import time
import unittest

import maic
from support import HERE, Case, fresh


class Interrupt(Case):
    def test_ctrl_c_cancels_the_run_and_keeps_what_finished(self):
        out = fresh("interrupt")
        timer = threading.Timer(1.5, os.kill, (os.getpid(), signal.SIGINT))
        start = time.monotonic()
        timer.start()
        try:
            with self.assertRaises(KeyboardInterrupt):
                maic.run(HERE / "interrupt.yaml", out, jobs=2, threads=2, no_cache=True,
                         quiet=True)
        finally:
            timer.cancel()
        self.assertLess(time.monotonic() - start, 15)  # the DEM node would run for minutes
        res = maic.Results(out)
        self.assertEqual(res.status, "cancelled")
        status = {row["node"]: row["status"] for row in res.provenance["nodes"]}
        self.assertEqual(status, {"log": "ran", "device": "cancelled"})
        self.assertEqual(res.nodes(), ["log"])


if __name__ == "__main__":
    unittest.main()
