"""Hidden cases of the chapter 1 review questions (the introduction).

Only inputs and literals live here; every expected number is computed by the
reference (``solutions.intro``, ``solutions.camera``, ``solutions.shading``) at
build time. The choice questions' keys are the one thing written by hand: the
number of the right option, as the statement lists the options (kept with the
options' text in ``CHOICES``, so a reordering must change both together).
"""
import numpy as np

from autograder.authoring.cases import Call
from solutions.camera import vanishing_point
from solutions.intro import (crescent_width, motion_blur_length, pixel_index, pinhole_spot_diameter,
                             projected_size, raindrop_depth, raindrop_disparity)
from solutions.shading import render_sphere, sphere_normals

# The literals of the notebook's questions (the notebook states the same values).
POLE = dict(height_m=3.0, near_m=12.0, far_m=30.0, focal_mm=35.0, direction=(1.0, -0.5, 4.0))
DROPS = dict(baseline_mm=3.0, focal_mm=1.5, depth_mm=400.0, disparity_um=3.6)
CHECKER = dict(light=180, dark=63, shadow=0.35)
TREE = dict(height_mm=7500.0, offset_deg=0.3)
CAR = dict(speed=25.0, exposure=0.004, focal_px=1200.0, near_m=4.0, far_m=60.0)
BIG_IMAGE = dict(shape=(48, 64), row_from_bottom=7, col_from_left=20)

# The keys of the choice questions: option numbers as the notebook lists them.
CHOICES = {
    "summer_option": 2,    # Q1: the summer project set out to build much of a visual system; vision is hard
    "lenet_option": 4,     # Q3: handwritten digits on bank cheques
    "ballard_option": 1,   # Q5: explicit, meaningful descriptions of physical objects from images
}
MATCHES = {                # Q8: concept -> the description number it matches
    "simple_cell_match": 2,
    "complex_cell_match": 4,
    "s_cells_match": 3,
    "c_cells_match": 1,
}


def summer_answers():
    return {"summer_option": CHOICES["summer_option"]}


def lenet_answers():
    return {"lenet_option": CHOICES["lenet_option"]}


def ballard_answers():
    return {"ballard_option": CHOICES["ballard_option"]}


def hubel_answers():
    return dict(MATCHES)


def projection_answers():
    p = POLE
    near = projected_size(p["height_m"], p["near_m"], focal_length=p["focal_mm"])
    far = projected_size(p["height_m"], p["far_m"], focal_length=p["focal_mm"])
    vp = vanishing_point(p["direction"], focal_length=p["focal_mm"])
    # Parallel projection: the image size does not depend on depth, so the ratio is 1.
    return {"near_mm": near, "far_mm": far, "perspective_ratio": near / far, "parallel_ratio": 1.0,
            "vp_x_mm": float(vp[0]), "vp_y_mm": float(vp[1])}


def raindrop_answers():
    d = DROPS
    disparity_mm = raindrop_disparity(d["depth_mm"], baseline=d["baseline_mm"], focal_length=d["focal_mm"])
    depth_mm = raindrop_depth(d["disparity_um"] / 1000.0, baseline=d["baseline_mm"], focal_length=d["focal_mm"])
    return {"disparity_um": 1000.0 * disparity_mm, "depth_m": depth_mm / 1000.0}


def checker_answers():
    c = CHECKER
    return {"a_mean": float(c["dark"]), "b_mean": float(round(c["light"] * c["shadow"])),
            "reflectance_ratio": c["light"] / c["dark"], "shadow_factor": round(c["light"] * c["shadow"]) / c["light"]}


def tree_answers():
    t = TREE
    return {"spot_mm": pinhole_spot_diameter(t["height_mm"]),
            "crescent_mm": crescent_width(t["height_mm"], offset_deg=t["offset_deg"])}


def blur_answers():
    c = CAR
    kw = dict(speed=c["speed"], exposure=c["exposure"], focal_length_px=c["focal_px"])
    return {"blur_near_px": motion_blur_length(c["near_m"], **kw), "blur_far_px": motion_blur_length(c["far_m"], **kw),
            "sharp_beyond_m": c["focal_px"] * c["speed"] * c["exposure"]}


def pixel_answers():
    b = BIG_IMAGE
    row, col = pixel_index(b["row_from_bottom"], b["col_from_left"], shape=b["shape"])
    return {"big_row": row, "big_col": col}


def pixel_index_cases(rng):
    calls = [
        Call("a wide image (rows differ from columns)", (7, 20), {"shape": (48, 64)}),
        Call("a tall image", (30, 5), {"shape": (90, 12)}),
        Call("the bottom-left pixel", (1, 1), {"shape": (20, 30)}),
        Call("the top-right pixel", (20, 30), {"shape": (20, 30)}),
        Call("a single row", (1, 4), {"shape": (1, 9)}),
    ]
    for _ in range(3):
        rows, cols = (int(v) for v in rng.integers(2, 200, size=2))
        calls.append(Call(f"random pixel of a {rows} x {cols} image",
                          (int(rng.integers(1, rows + 1)), int(rng.integers(1, cols + 1))), {"shape": (rows, cols)}))
    return calls


def _sphere_case(size, direction, intensity, albedo=1.0):
    normals, _ = sphere_normals(size)
    return render_sphere(size, [(direction, intensity)], albedo=albedo), normals


def recover_light_cases(rng):
    calls = [
        Call("a light from the upper left, part of the sphere in shadow", _sphere_case(24, (-1.0, -1.0, 1.0), 1.0)),
        Call("a grazing light from the right: half the sphere dark", _sphere_case(32, (3.0, 0.2, 0.5), 0.9, 0.6)),
        Call("a light from below, dim", _sphere_case(20, (0.0, 2.0, 1.0), 0.3)),
        Call("a light slightly behind the sphere", _sphere_case(28, (1.0, 1.0, -0.3), 1.5, 0.8)),
    ]
    for k in range(2):
        direction = rng.normal(size=3)
        direction[2] = abs(direction[2]) + 0.2
        calls.append(Call(f"a random light {k + 1}", _sphere_case(int(rng.integers(16, 40)), tuple(direction),
                                                                   float(rng.uniform(0.2, 2.0)))))
    # Not a sphere: a random field of unit normals, some facing away from the light.
    normals = rng.normal(size=(9, 11, 3))
    normals[..., 2] = np.abs(normals[..., 2])
    normals /= np.linalg.norm(normals, axis=-1, keepdims=True)
    light = np.array([0.5, -0.3, 0.8])
    image = 0.7 * np.maximum(0.0, normals @ (light / np.linalg.norm(light)))
    calls.append(Call("a random normal field (not a sphere), with shadowed pixels", (image, normals)))
    calls.append(Call("float32 inputs still give float64", tuple(a.astype(np.float32) for a in
                                                               _sphere_case(18, (0.4, -0.6, 1.0), 1.0)),
                      exact_dtype=True, rtol=1e-5, atol=1e-6))
    return calls
