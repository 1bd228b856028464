"""Hidden cases of the histogram-equalisation assignment.

Only inputs live here; every expected value is computed by the reference in
``solutions`` at build time. ``rng`` is seeded per case set by the build.
"""
import numpy as np
from skimage import data

from autograder.authoring.cases import Call
from solutions.intensity import equalization_table

# The image of Part A. The notebook shows the same literal; a test keeps them equal.
TABLE_IMAGE = np.array([[2, 2, 3, 3],
                        [1, 2, 3, 6],
                        [1, 2, 3, 3],
                        [0, 1, 2, 2]])


def table_answers():
    """Part A: the variables the student fills in, as the reference computes them."""
    table = equalization_table(TABLE_IMAGE)
    return {
        "levels": table.levels,
        "counts": table.counts,
        "running_sum": table.running_sum,
        "mapped": table.mapped,
    }


def equalize_histogram_cases(rng):
    """Part B: calls of ``equalize_histogram``; the reference gives the answers."""
    notes = np.array([[4, 4, 4, 4, 4], [3, 4, 5, 4, 3], [3, 5, 5, 5, 3],
                      [3, 4, 5, 4, 3], [4, 4, 4, 4, 4]])
    cases = [Call("the notes' 5x5 example", (notes,), {"levels": 8}, exact_dtype=True)]
    for shape, levels in [((7, 5), 8), ((16, 16), 16), ((33, 20), 256), ((1, 9), 4)]:
        image = rng.integers(0, levels, size=shape)
        cases.append(Call(f"random {shape[0]}x{shape[1]}, L={levels}", (image,), {"levels": levels}, exact_dtype=True))
    cases.append(Call("constant image", (np.full((6, 4), 3, dtype=np.uint8),), {"levels": 8}, exact_dtype=True))
    two = np.where(rng.random((9, 9)) < 0.3, 0, 15).astype(np.int32)
    cases.append(Call("only levels 0 and L-1", (two,), {"levels": 16}, exact_dtype=True))
    # 1/2 * 5 = 2.5 exactly: half up gives 3, half to even gives 2.
    cases.append(Call("rounding tie", (np.array([[0, 5]], dtype=np.uint8),), {"levels": 6}, exact_dtype=True))
    tie = np.array([[0, 0, 1, 1, 1, 1, 2, 3]], dtype=np.int16)  # 2/8 * 6 = 1.5, 6/8 * 6 = 4.5
    cases.append(Call("rounding ties, L=7", (tie,), {"levels": 7}, exact_dtype=True))
    camera = data.camera()[::4, ::4]
    cases.append(Call("8-bit photo (camera)", (camera,), {"levels": 256}, exact_dtype=True))
    coins = data.coins()[::4, ::4]
    cases.append(Call("8-bit photo (coins)", (coins,), {"levels": 256}, exact_dtype=True))
    return cases
