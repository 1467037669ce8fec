"""Whether a call runs without the GIL, decided without timing: with the switch interval made huge, a thread
holding the GIL is never preempted, so the main thread (which gives the GIL up at every turn with sleep(0))
runs while the call is in flight only if the call itself releases the GIL. Returns the main thread's turns
during the call (0 or 1 for a call that holds the GIL throughout) and the call's result."""

import sys
import threading
import time


def counts_during(call):
    state = {"started": False, "done": False, "result": None}

    def work():
        state["started"] = True
        state["result"] = call()
        state["done"] = True

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        t = threading.Thread(target=work)
        n = 0
        t.start()
        while not state["done"]:
            if state["started"]:
                n += 1
            time.sleep(0)  # releases the GIL: the worker gets it whenever it waits for it
        t.join()
    finally:
        sys.setswitchinterval(interval)
    return n, state["result"]
