"""Whether a call runs without the GIL: the main thread counts while the call runs in another thread. Holding
the GIL for the whole call, the library would let the counter move only before and after it."""

import threading


def counts_during(call):
    state = {"started": False, "done": False, "result": None}

    def work():
        state["started"] = True
        state["result"] = call()
        state["done"] = True

    t = threading.Thread(target=work)
    n = 0
    t.start()
    while not state["done"]:
        if state["started"]:
            n += 1
    t.join()
    return n, state["result"]
