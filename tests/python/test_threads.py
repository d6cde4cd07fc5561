"""The GIL is released while rendering; frames from several threads are all right."""
import threading
import time

import numpy as np

import ptvr
from conftest import POST


def test_gil_is_released_while_rendering():
    mesh = ptvr.read(POST)
    ptvr.render(mesh, size=(32, 32))  # the context exists
    counter, done = [0], threading.Event()

    def spin():
        while not done.is_set():
            counter[0] += 1

    t = threading.Thread(target=spin)
    t.start()
    start = counter[0]
    ptvr.render(mesh, size=(256, 256), renderer="reference")  # the CPU ray caster: a long frame
    ran = counter[0] - start
    done.set()
    t.join()
    assert ran > 1000, ran


def test_two_threads_render_the_same_frames_as_one():
    mesh = ptvr.read(POST)
    views = [dict(azimuth=a, size=(48, 40)) for a in (0, 40, 80, 120)]
    serial = [ptvr.render(mesh, **v) for v in views]
    results, errors = {}, []

    def worker(i):
        try:
            for k in range(3):
                results[(i, k)] = ptvr.render(mesh, **views[(i + k) % 4])
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    for (i, k), image in results.items():
        assert np.array_equal(image, serial[(i + k) % 4])


def test_errors_from_threads_are_exceptions_there():
    caught = []

    def bad():
        try:
            ptvr.render(POST, zoom=0)
        except ptvr.Error as e:
            caught.append(str(e))

    t = threading.Thread(target=bad)
    t.start()
    t.join()
    assert caught and "--zoom" in caught[0]
