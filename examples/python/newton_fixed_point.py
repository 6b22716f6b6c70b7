"""A stride map's fixed point by plain NumPy Newton, compared with pdw.analyse's: the stride map P
is a Python function (pdw.stride_map), its Jacobian exact where the model has one.

    PYTHONPATH=build/python python3 examples/python/newton_fixed_point.py [WALKER.json]"""
import pathlib
import sys

import numpy as np

import pdw

ROOT = pathlib.Path(__file__).resolve().parents[2]
walker = pdw.load_walker(sys.argv[1] if len(sys.argv) > 1 else ROOT / "assets/walkers/compass-gait.json")
P = pdw.stride_map(walker)

x = walker.start if walker.start is not None else pdw.simulate(walker, steps=20).sections[-1]
for _ in range(30):
    x = P(x)  # a few strides first: Newton from near the gait
for iteration in range(20):
    residual = P(x) - x
    print(f"Newton {iteration}: |P(x) - x| = {np.max(np.abs(residual)):.3e}")
    if np.max(np.abs(residual)) < 1e-12:
        break
    x = x - np.linalg.solve(P.jacobian(x) - np.eye(P.dimension), residual)

multipliers = np.linalg.eigvals(P.jacobian(x))
gait = pdw.analyse(walker, steps=80)
difference = np.max(np.abs(x - gait.fixed_point))
print("fixed point (NumPy):      ", x)
print("fixed point (pdw.analyse):", gait.fixed_point)
print(f"|difference| = {difference:.3e}; max |multiplier| NumPy {np.max(np.abs(multipliers)):.12f}, "
      f"pdw.analyse {gait.max_floquet_modulus:.12f} (Jacobian {'exact' if P.exact else 'by finite differences'})")
sys.exit(0 if difference < 1e-8 else 1)
