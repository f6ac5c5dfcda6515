"""A long run releases the GIL (another Python thread keeps running) and Ctrl-C stops it with
KeyboardInterrupt within a moment (the engine's cancel flag, read before each block of workers)."""

import _thread
import threading
import time

import pytest


def test_ctrl_c_stops_a_long_run_which_left_the_gil_to_other_threads(ergopop):
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.002)

    counter = threading.Thread(target=count)
    counter.start()
    # Ctrl-C as the terminal delivers it, 0.5 s in: the SIGINT handler's KeyboardInterrupt.
    timer = threading.Timer(0.5, _thread.interrupt_main)
    started = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            # 2·10⁹ workers: about a minute on two cores if nothing stopped it.
            ergopop.run("drilling", workers=2_000_000_000)
    finally:
        stopped = time.monotonic()
        stop.set()
        counter.join()
        timer.cancel()
    assert stopped - started < 10.0
    assert len([t for t in ticks if started < t < stopped]) > 20  # the other thread ran meanwhile
    # The module is usable again at once.
    assert ergopop.run("drilling", workers=100)["workers"] == 100
