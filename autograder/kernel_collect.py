"""The final collection step, as it runs *inside* the student's kernel.

This file's source is sent to the kernel after every student cell has run
(it is never imported by the trusted side, and it imports nothing of ours).
It only produces answers: results go to ``answers_dir`` as ``.npy`` files
written with ``allow_pickle=False`` plus a small JSON record per case. The
trusted scorer decides what they are worth; a forged file earns points only
if it holds the right answer.
"""


def _cvc_collect(plan, inputs_dir, answers_dir, case_seconds):
    import json
    import os
    import signal

    import numpy

    def write(folder, record, parts=()):
        os.makedirs(folder, exist_ok=True)
        try:
            for i, part in enumerate(parts):
                with open(os.path.join(folder, f"{i}.npy"), "wb") as f:
                    numpy.lib.format.write_array(f, part, allow_pickle=False)
        except Exception as exc:  # object arrays and the like are not answers
            record = {"status": "unsupported", "error": f"{type(exc).__name__}: {exc}"}
        with open(os.path.join(folder, "result.json"), "w") as f:
            json.dump(record, f)

    def encode(value):
        if isinstance(value, tuple):
            return "tuple", [numpy.asarray(v) for v in value]
        return "single", [numpy.asarray(value)]

    def load(folder, ref):
        if "npy" in ref:
            return numpy.load(os.path.join(folder, ref["npy"]), allow_pickle=False)
        return ref["value"]

    class CaseTimeout(BaseException):
        pass

    def on_alarm(signum, frame):
        raise CaseTimeout()

    namespace = globals()
    for item in plan:
        out = os.path.join(answers_dir, item["test"])
        if item["kind"] == "answers":
            for name in item["cases"]:
                if name not in namespace:
                    write(os.path.join(out, name), {"status": "missing", "error": f"{name} is not defined"})
                    continue
                try:
                    structure, parts = encode(namespace[name])
                    write(os.path.join(out, name), {"status": "ok", "structure": structure}, parts)
                except Exception as exc:
                    write(os.path.join(out, name), {"status": "unsupported", "error": f"{type(exc).__name__}: {exc}"})
            continue
        function = namespace.get(item["function"])
        folder = os.path.join(inputs_dir, item["test"])
        for case in item["cases"]:
            target = os.path.join(out, case)
            if not callable(function):
                write(target, {"status": "missing", "error": f"{item['function']} is not defined"})
                continue
            with open(os.path.join(folder, f"{case}.json")) as f:
                spec = json.load(f)
            args = [load(folder, a) for a in spec["args"]]
            kwargs = {k: load(folder, v) for k, v in spec["kwargs"].items()}
            previous = signal.signal(signal.SIGALRM, on_alarm)
            signal.setitimer(signal.ITIMER_REAL, case_seconds)
            try:
                result = function(*args, **kwargs)
                signal.setitimer(signal.ITIMER_REAL, 0)
                structure, parts = encode(result)
                write(target, {"status": "ok", "structure": structure}, parts)
            except CaseTimeout:
                write(target, {"status": "timeout", "error": f"took longer than {case_seconds} s"})
            except Exception as exc:
                write(target, {"status": "error", "error": f"{type(exc).__name__}: {exc}"})
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0)
                signal.signal(signal.SIGALRM, previous)
