"""The final collection step, as it runs *inside* the student's kernel.

This file's source is sent to the kernel after every student cell has run
(it is never imported by the trusted side, and it imports nothing of ours).

The kernel's main thread forks a *collector*; the guard installed before the
first student cell (``in_kernel/guard.py``) runs first in every forked child: in
the collector it stops every other process of the box (the kernel itself with
all the student's threads) and empties the answers folder, and in every
collection process it arms the banned-function trap. The collector then
forks one process per test, which calls the student's function on the hidden
inputs and writes each case (see :mod:`autograder.formats.answers` for the format).
A test whose process ends with status 117 (the guard's banned exit) gets a
``banned`` marker. Nothing here decides a grade: the trusted side reads the
files with its own caps and compares them with expected values it alone has.
"""


def _cvc_collect(plan, inputs_dir, answers_dir, case_seconds, whole_box=False):
    import os
    import signal
    import time

    def run_collector():
        import json
        import signal
        import sys
        import time

        import numpy

        # The kernel's output streams belong to a process that is now stopped:
        # a print from the student's function must not block on its pipe.
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.dup2(null, 2)
        sys.stdout = sys.stderr = open(os.devnull, "w")
        namespace = globals()
        flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW

        def write(folder, record, parts=()):
            os.makedirs(folder, exist_ok=True)
            try:
                for i, part in enumerate(parts):
                    with os.fdopen(os.open(os.path.join(folder, f"{i}.npy"), flags, 0o600), "wb") as f:
                        numpy.lib.format.write_array(f, part, allow_pickle=False)
                record = dict(record, parts=len(parts))
            except BaseException as exc:  # object arrays and the like are not answers
                record = {"status": "unsupported", "error": type(exc).__name__}
            with os.fdopen(os.open(os.path.join(folder, "result.json"), flags, 0o600), "w") as f:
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

        def answers_test(item, out):
            for name in item["cases"]:
                target = os.path.join(out, name)
                if name not in namespace:
                    write(target, {"status": "missing"})
                    continue
                try:
                    structure, parts = encode(namespace[name])
                except BaseException as exc:
                    write(target, {"status": "unsupported", "error": type(exc).__name__})
                    continue
                write(target, {"status": "ok", "structure": structure}, parts)

        def call_test(item, out):
            function = namespace.get(item["function"])
            folder = os.path.join(inputs_dir, item["test"])
            signal.signal(signal.SIGALRM, on_alarm)
            for case in item["cases"]:
                target = os.path.join(out, case)
                if not callable(function):
                    write(target, {"status": "missing"})
                    continue
                with open(os.path.join(folder, f"{case}.json")) as f:
                    spec = json.load(f)
                args = [load(folder, a) for a in spec["args"]]
                kwargs = {k: load(folder, v) for k, v in spec["kwargs"].items()}
                signal.setitimer(signal.ITIMER_REAL, case_seconds)
                try:
                    result = function(*args, **kwargs)
                    structure, parts = encode(result)
                    signal.setitimer(signal.ITIMER_REAL, 0)
                except CaseTimeout:
                    write(target, {"status": "timeout"})
                    continue
                except BaseException as exc:  # SystemExit from an __array__ too: the student's failure
                    signal.setitimer(signal.ITIMER_REAL, 0)
                    write(target, {"status": "error", "error": type(exc).__name__})
                    continue
                write(target, {"status": "ok", "structure": structure}, parts)

        def run_in_child(item, out, cases, deadline):
            """One process for ``cases`` of a test; its exit status (None if it was killed)."""
            pid = os.fork()
            if pid == 0:
                try:
                    (answers_test if item["kind"] == "answers" else call_test)(dict(item, cases=cases), out)
                finally:
                    os._exit(0)
            while time.monotonic() < deadline:
                done, status = os.waitpid(pid, os.WNOHANG)
                if done:
                    return status
                time.sleep(0.01)
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            return None

        def recorded(out, case):
            return os.path.lexists(os.path.join(out, case, "result.json"))

        for item in plan:
            out = os.path.join(answers_dir, item["test"])
            os.makedirs(out, exist_ok=True)
            cases = list(item["cases"])
            # One budget per test, however often its process has to be restarted.
            deadline = time.monotonic() + len(cases) * case_seconds + 5
            while cases and time.monotonic() < deadline:
                status = run_in_child(item, out, cases, deadline)
                code = os.WEXITSTATUS(status) if status is not None and os.WIFEXITED(status) else None
                if code == 117:  # the guard's banned exit: the whole test is void
                    os.close(os.open(os.path.join(out, "banned"), flags, 0o600))
                    break
                if code == 0:
                    break
                # The process crashed or was stopped: the first case without a record is
                # the one it died in (118: a timeout that fired inside the guard's trap).
                # The cases after it get a fresh process.
                left = [c for c in cases if not recorded(out, c)]
                if not left:
                    break
                if code == 118 or status is None:
                    write(os.path.join(out, left[0]), {"status": "timeout"})
                cases = left[1:]
        os.close(os.open(os.path.join(answers_dir, "done"), flags, 0o600))

    try:
        _cvc_preload(globals())
    except BaseException:  # noqa: BLE001 - preloading is a courtesy: it must never stop the collection
        pass
    if whole_box:
        # Inside the box's own PID namespace, -1 is every process but this kernel and
        # the namespace's init: processes the student left behind (a fork bomb's idle
        # copies) would otherwise hold every pid the collector needs.
        try:
            os.kill(-1, signal.SIGKILL)
        except OSError:
            pass
    for attempt in range(50):
        try:  # reap the killed children, so that their pids are free again
            while os.waitpid(-1, os.WNOHANG)[0]:
                pass
        except ChildProcessError:
            pass
        try:
            pid = os.fork()
            break
        except BlockingIOError:
            time.sleep(0.05)
    else:
        return
    if pid == 0:
        try:
            run_collector()
        finally:
            os._exit(0)
    os.waitpid(pid, 0)


def _cvc_preload(namespace):
    """Import, here in the kernel, what the student's functions would import while the cases run.

    In an armed process a module not loaded yet is read from its ``.pyc`` (``marshal.loads``),
    which the guard cannot tell from loading forged code, so it ends the test: an honest
    ``import statistics`` inside a function, or ``scipy.stats.norm`` after a bare
    ``import scipy`` (scipy loads its submodules on first use), would score 0. Importing
    them in the student's own, unarmed kernel gives the student nothing new.
    """
    import dis
    import types

    # Exact types only, read without attribute lookups: isinstance() reads a global's
    # __class__, vars() a metaclass's __dict__, hasattr() a module's __getattr__, each a
    # student's property that could raise (a dead weakref.proxy) or never return, here in
    # the kernel's main thread once the plan exists.
    class_dict = vars(type)["__dict__"].__get__
    module_dict = vars(types.ModuleType)["__dict__"].__get__
    codes, modules = [], []
    for value in list(namespace.values()):
        kind = type(value)
        if kind is types.ModuleType:
            modules.append(value)
        elif kind is types.FunctionType:
            codes.append(value.__code__)
        elif issubclass(kind, type):
            for v in list(class_dict(value).values()):
                if type(v) in (staticmethod, classmethod):
                    v = v.__func__
                if type(v) is types.FunctionType:
                    codes.append(v.__code__)
    seen, names = set(), set()
    while codes:
        code = codes.pop()
        if code in seen:
            continue
        seen.add(code)
        names.update(code.co_names)
        codes.extend(c for c in code.co_consts if isinstance(c, types.CodeType))
        for instruction in dis.get_instructions(code):
            if instruction.opname == "IMPORT_NAME":
                _cvc_try_import(instruction.argval)
    for module in modules:
        own = module_dict(module)
        package = own.get("__name__")
        if "__path__" not in own or type(package) is not str:
            continue  # not a package: it has no submodules to load
        for name in names:
            if type(name) is str and name not in own:
                _cvc_try_import(package + "." + name)


def _cvc_try_import(name):
    import importlib.util

    try:
        if importlib.util.find_spec(name) is not None:
            __import__(name)
    except BaseException:  # noqa: BLE001 - the student's own code, run as the student would
        pass
