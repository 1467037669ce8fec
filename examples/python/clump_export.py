"""Clump a grain and write it for YADE (textClumps) with exact union mass properties (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/clump_export.py
"""

import pathlib

import grainshape as gs

grain = pathlib.Path(__file__).resolve().parent.parent / "grains" / "rock_001.ply"
particle = gs.read(grain)[0]

clump = gs.generate_clump(particle.mesh, "optimised", spheres=8)
u = gs.union_properties(clump)
solid = gs.mass_properties(particle.mesh)
print(f"{len(clump)} spheres: union volume {u.volume:.4g} vs particle {solid.volume:.4g} "
      f"({100 * (u.volume / solid.volume - 1):+.1f} %), sum of sphere volumes {u.sphere_volume_sum:.4g}")

# The grain is in millimetres; YADE wants SI units: 2650 kg/m³.
report = gs.write_export("yade-clumps", "rock_001_yade.txt", clumps=[clump], input_unit="mm", density=2650)
p = report.particles[0]
print(f"mass {p.mass:.4g} kg, principal moments {p.principal_moments} kg m²")
print("wrote", ", ".join(report.files))
