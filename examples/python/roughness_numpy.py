"""The ISO roughness chain on a numpy height map (docs/python.md): a cosine of amplitude 1 µm over whole
periods on a tilted plane. The least-squares plane takes the tilt and nothing of the cosine (which is
orthogonal to 1 and x over whole periods), so Sq is A/sqrt(2).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/roughness_numpy.py
"""

import numpy as np

import grainshape as gs

dx = 1e-6  # 1 µm sampling, metres
x = np.arange(500) * dx
y = np.arange(100)[:, None] * dx
z = 1e-6 * np.cos(2 * np.pi * x / 100e-6) + 0.01 * x + 0.02 * y  # heights, metres

r = gs.roughness_chain(z, dx, form="plane")
p = r.parameters
print(f"Sa {p.Sa:.4g} m, Sq {p.Sq:.4g} m (A/sqrt(2) = {1e-6 / np.sqrt(2):.4g}), Sku {p.Sku:.3f}, Sdr {p.Sdr:.3g}")
