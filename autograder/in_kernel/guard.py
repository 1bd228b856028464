"""The runtime guard, as it runs *inside* the student's kernel.

This file's source is sent to the kernel right after it starts, before any
student cell, and ``_cvc_install_guard(parent_pid, plan_path, answers_dir,
whole_box)`` is called once
(like ``in_kernel/collect.py`` it is never imported by the trusted side and it
imports nothing of ours). The call then removes its own name from the
namespace. What it leaves behind cannot be removed or reached by name:

* an audit hook (``sys.addaudithook``: no API removes or lists hooks);
* an after-fork callback (``os.register_at_fork``: none unregisters it) that,
  in a child forked while ``plan_path`` exists, arms a profile function
  (``sys.setprofile``) detecting calls of the plan's banned functions.

Both are bound methods of plain tuples of immutable things (ints, strs,
frozensets, code objects, builtin functions captured at install time). Their
functions use only ``self`` and locals: no global or builtin name is looked
up, so nothing a student can rebind changes what they do. A plain ``tuple``
refuses ``__class__`` assignment, the functions' ``__code__`` cannot be
replaced (the hook refuses ``object.__setattr__`` of ``__code__``) and they
have no defaults or closures.

The collector. The first child the kernel forks once ``plan_path`` exists is
the collector (``in_kernel/collect.py``). Before anything else runs in it, the
callback waits until every unarmed process is stopped, then empties
``answers_dir``; only then is the trap armed. With ``whole_box`` (the
sandbox), the grader freezes every process that existed when the plan
appeared (the kernel with every thread the student started, and every process
the student left running) with the cgroup freezer, which no signal from inside
can undo, and then writes ``frozen`` next to the plan; the collector waits for
that file. Without the box (trusted code only) it SIGSTOPs the kernel itself.
If the box cannot be stopped or emptied the collector ends with status 119.
So every answer file is written after that moment, by an armed process.

Rules. A *collection process* is one whose pid is not ``parent_pid`` while
``plan_path`` exists (the trusted side creates it, read-only for the kernel,
at collection time only). There, the hook ends the process with exit status
117 on any of: ``sys.setprofile`` while a profile is set (so only the arming
call passes), ``sys.settrace``, ``os.fork``/``os.forkpty`` except in the direct
child of the kernel (the collector's own child forks the per-test
grandchildren), ``os.kill``/``os.killpg``/``signal.pthread_kill`` except in
that child, ``subprocess.Popen``, ``os.system``, ``os.exec``,
``os.posix_spawn``, ``os.spawn``, ``pty.spawn``, ``ctypes.*``,
``gc.get_objects``/``get_referrers``/``get_referents``,
``sys._current_frames``, ``code.__new__``, ``marshal.load(s)``,
``pickle.find_class``, ``object.__setattr__`` of ``__code__``, ``exec`` of a
code object not compiled from a file of the Python installation or the venv,
and ``compile`` of a source claiming such a file but differing from it.
Elsewhere (the student's own cells) the hook refuses, with PermissionError,
only gc introspection and ``__code__`` assignment.

The profile function, in every thread that has it, ends the process with 117
when a banned function runs (Python code identified by code object, numpy's
dispatchers by their implementation or their Python dispatcher stub, C
functions by identity or ``__module__``, banned modules by the directory of
their code) while the graded function whose list bans it is on the stack,
or while no graded function is on the stack at all (results computed lazily
by ``__array__`` and the like, or a graded name bound to a non-function).
Any exception raised inside the profile function (typically the collector's
own SIGALRM timeout landing there) ends the process with 118, since letting
it propagate would silently remove the profile. A new thread (counted with
``_thread._count``) or a call of ``_thread.start_new_thread`` ends it with 117.
"""


def _cvc_no_exec(program_hex, seccomp_nr):
    """Install the grader's no-execve seccomp filter on every thread of the kernel (TSYNC).

    Runs before any student cell; children inherit it. Raises if it cannot.
    """
    import ctypes

    globals().pop("_cvc_no_exec", None)
    program = bytes.fromhex(program_hex)

    class SockFprog(ctypes.Structure):
        _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.c_void_p)]

    buffer = ctypes.create_string_buffer(program, len(program))
    fprog = SockFprog(len(program) // 8, ctypes.addressof(buffer))
    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    # SECCOMP_SET_MODE_FILTER (1) with SECCOMP_FILTER_FLAG_TSYNC (1): every thread at once.
    if libc.syscall(ctypes.c_long(seccomp_nr), ctypes.c_long(1), ctypes.c_long(1), ctypes.byref(fprog)) != 0:
        raise OSError(ctypes.get_errno(), "the grader's seccomp filter could not be installed")


def _cvc_install_guard(parent_pid, plan_path, answers_dir="", whole_box=False, work_dir=""):
    import _thread
    import os
    import posix
    import sys
    import types
    from json.decoder import JSONDecoder

    try:
        import numpy
    except Exception:  # noqa: BLE001 - no numpy, nothing of numpy to snapshot
        numpy = None
    # numpy's namespace as it is before any student code: rebinding np.histogram
    # later does not hide the real one.
    snapshot = tuple(vars(numpy).items()) if numpy is not None else ()
    multiarray = getattr(sys.modules.get("numpy._core.multiarray"), "__file__", None) or ""

    # Where third-party packages live, by top-level name, before any student code runs.
    packages = []
    for entry in sys.path:
        if "site-packages" not in entry or not os.path.isdir(entry):
            continue
        for name in os.listdir(entry):
            path = os.path.join(entry, name)
            if os.path.isdir(path) and name.isidentifier():
                packages.append((name, path))
    packages = tuple(packages)
    trusted = tuple(sorted({os.path.join(p, "lib") + "/" for p in (sys.base_prefix, sys.prefix, sys.exec_prefix)}))
    # Cells get file names under a folder that cannot exist in the box (its root is
    # read-only), so the trap can tell a cell from a module the student wrote to disk.
    try:
        import ipykernel.compiler

        ipykernel.compiler.get_tmp_directory = lambda: "/cvc-cells"
    except ImportError:  # not an ipykernel: no cells to name
        pass

    def _bad_import(self, args):
        """Whether an ``import`` event loads a forbidden module, or an extension from elsewhere."""
        name, filename = args[0], args[1]
        if self[18](name) is not self[19]:
            return True
        for part in name.split("."):  # zz._xxsubinterpreters is _xxsubinterpreters
            if part in self[24]:
                return True
        if filename is None:
            return False
        if self[18](filename) is not self[19]:
            return True
        if not filename.startswith(self[12]) or "/../" in filename or "/./" in filename:
            return True
        try:
            return self[25](filename).st_mode & 0o170000 == 0o120000  # a symlink
        except:  # noqa: E722
            return True

    def _hook(self, event, args):
        # self: (watched, exit_, write, getpid, getppid, stat, getprofile, parent, plan, perm,
        #        gc_events, kill_events, trusted, fopen, fread, fclose, rdonly, code_type, type, str, bytes)
        if event not in self[0] and not event.startswith("ctypes."):
            return
        collecting = False
        if self[3]() != self[7]:
            try:
                self[5](self[8])
                collecting = True
            except:  # noqa: E722 - no plan: not collecting (a bare except needs no name)
                collecting = False
        if not collecting:
            if event in self[10] or (event == "object.__setattr__" and args[1] == "__code__"):
                raise self[9]("not allowed in a graded notebook")
            if event == "exec" and self[18](args[0]) is self[17] and not args[0].co_filename.startswith(self[23]):
                # Only cells, the installation, the venv and the release's own helper
                # files run: a module the student wrote to disk is never imported.
                raise self[9]("code from a file the grader did not provide")
            if event.startswith("ctypes."):
                # Native calls could fork without the at-fork callback, or rewrite the
                # guard in memory: none is needed once the guard is in.
                raise self[9]("native calls are not allowed in a graded notebook")
            if event == "cpython.PyInterpreterState_New":
                # A new interpreter has none of this guard's hooks (they are per interpreter).
                raise self[9]("no new interpreter may start in a graded notebook")
            if event == "import" and self[26](self, args):
                # CPython's own test and subinterpreter modules poke memory or run code
                # in an interpreter without this hook; an extension loaded from anywhere
                # but the installation (a link to one included) is the student's code.
                raise self[9]("this module is not allowed in a graded notebook")
            if event == "open":
                # Writing /proc/self/mem rewrites even read-only, executable memory.
                path = args[0]
                if self[18](path) is self[20]:
                    path = path.decode("latin-1")
                if (self[18](path) is self[19] and "/proc" in path and self[18](args[2]) is self[22]
                        and args[2] & 3):
                    raise self[9]("no process memory may be written")
            if event in self[21]:
                # In the kernel itself, once the plan exists, no process may start
                # but by fork (whose child the at-fork callback arms): a program
                # started any other way would run unarmed while the cases run.
                try:
                    self[5](self[8])
                except:  # noqa: E722 - no plan yet: allowed
                    return
                raise self[9]("no new program may start while the hidden cases run")
            return
        exit_ = self[1]
        write = self[2]
        status = 0
        if event in self[11] or event.startswith("ctypes."):
            status = 117
        elif event == "object.__setattr__":
            if args[1] == "__code__":
                status = 117
        elif event == "sys.setprofile":
            if self[6]() is not None:
                status = 117
        elif event == "import":
            if self[26](self, args):
                status = 117
        elif event == "cpython.PyInterpreterState_New":
            status = 117
        elif event == "open":
            # /proc/self/mem (or another process's) open for writing would let the
            # graded call rewrite the trap's state in memory, addresses being id()s.
            path = args[0]
            if self[18](path) is self[20]:
                path = path.decode("latin-1")
            if self[18](path) is self[19] and "/proc" in path and self[18](args[2]) is self[22] and args[2] & 3:
                status = 117
        elif event in ("os.fork", "os.forkpty", "os.kill", "os.killpg", "signal.pthread_kill"):
            if self[4]() != self[7]:
                status = 117
        elif event == "exec":
            code = args[0]
            if self[18](code) is not self[17]:
                status = 117
            else:
                name = code.co_filename
                if not name.startswith(self[12]) or "/../" in name or "/./" in name:
                    status = 117
        elif event == "compile":
            source = args[0]
            name = args[1]
            if self[18](name) is self[19] and name.startswith(self[12]):
                if "/../" in name or "/./" in name:
                    status = 117
                elif self[18](source) is self[19]:
                    source = source.encode("utf-8", "surrogateescape")
                if status == 0 and self[18](source) is not self[20]:
                    status = 117
                if status == 0:
                    try:
                        fd = self[13](name, self[16])
                        try:
                            chunks = []
                            while True:
                                chunk = self[14](fd, 1 << 20)
                                if not chunk:
                                    break
                                chunks.append(chunk)
                        finally:
                            self[15](fd)
                        if b"".join(chunks) != source:
                            status = 117
                    except:  # noqa: E722
                        status = 117
        if status:
            try:
                write(2, b"cvc-guard: stopped a forbidden operation while the hidden cases ran\n")
            except:  # noqa: E722
                pass
            exit_(status)

    def _profile(self, frame, event, arg):
        # self: (exit_, write, count, base_count, entries, graded, thread_starts, type, str)
        try:
            if self[2]() != self[3]:
                status = 117
            elif event == "call":
                code = frame.f_code
                if not code.co_filename.startswith(self[9]) and code not in self[10]:
                    # Code from a file the student wrote (a copy of a banned function
                    # imported from /tmp): only cells, the installation and the venv run.
                    self[0](117)
                key = (code.co_name, code.co_filename)
                hits = ()
                for name, codes, pairs, dirs, cfuncs, cmods in self[4]:
                    if code in codes or key in pairs or code.co_filename.startswith(dirs):
                        hits = hits + (name,)
                if not hits:
                    return
                start = frame.f_back
                status = 0
            elif event == "c_call":
                if arg in self[6]:
                    status = 117
                else:
                    module = arg.__module__
                    module = (module + ".") if self[7](module) is self[8] else ""
                    hits = ()
                    for name, codes, pairs, dirs, cfuncs, cmods in self[4]:
                        if arg in cfuncs or module.startswith(cmods):
                            hits = hits + (name,)
                    if not hits:
                        return
                    start = frame
                    status = 0
            else:
                return
            if status == 0:
                seen = False
                f = start
                while f is not None and status == 0:
                    c = f.f_code
                    for gcode, gnames in self[5]:
                        if c is gcode:
                            seen = True
                            for name in hits:
                                if name in gnames:
                                    status = 117
                    f = f.f_back
                if not seen:
                    status = 117
            if status:
                try:
                    self[1](2, b"cvc-guard: a banned function ran while the hidden cases ran\n")
                except:  # noqa: E722
                    pass
                self[0](status)
        except:  # noqa: E722 - an exception here would silently remove the profile
            self[0](118)

    def _freeze(self):
        """In the collector (the kernel's first child once the plan exists): stop every
        other process, wait until all their threads are stopped, empty the answers folder.

        From then on the only processes that run are this one and its armed children:
        nothing unarmed (the kernel with the student's threads, processes the student
        started earlier) can write an answer, and nothing written before survives.
        """
        (exit_, getpid, kill, listdir, lstat, unlink, rmdir, fopen, fread, fclose, rdonly, sleep,
         parent, answers, whole_box, sigstop, stat, frozen) = self
        me = "%d" % getpid()
        kernel = "%d" % parent
        stopped = False
        if whole_box:
            # In the box the grader freezes every unarmed process with the cgroup
            # freezer (no signal can thaw it) and then writes `frozen`, in a folder
            # only it can write: wait for that (about 30 s at most).
            for _ in "0123456789" * 300:
                try:
                    stat(frozen)
                    stopped = True
                    break
                except:  # noqa: E722 - not yet
                    sleep(0.01)
            if not stopped:
                exit_(119)
        # Without the box (trusted code only), SIGSTOP the kernel and wait for it.
        for _ in ("" if stopped else "0123456789" * 30):  # about 3 s; no builtin (range) is looked up
            try:
                kill(parent, sigstop)
            except:  # noqa: E722 - nothing else left to signal
                pass
            running = False
            for name in listdir("/proc"):
                if not name.isdigit() or name == me or name != kernel:
                    continue
                try:
                    tasks = listdir("/proc/" + name + "/task")
                except:  # noqa: E722 - it has just exited
                    continue
                for task in tasks:
                    try:
                        fd = fopen("/proc/" + name + "/task/" + task + "/stat", rdonly)
                        try:
                            data = fread(fd, 4096)
                        finally:
                            fclose(fd)
                    except:  # noqa: E722
                        continue
                    state = data.rpartition(b")")[2].split()[:1]
                    if state and state[0] not in b"TtZX":
                        running = True
            if not running:
                stopped = True
                break
            sleep(0.01)
        if not stopped:
            exit_(119)
        if not answers:
            return
        stack = [answers]
        folders = []
        while stack:
            folder = stack.pop()
            for name in listdir(folder):
                path = folder + "/" + name
                try:
                    if lstat(path).st_mode & 0o170000 == 0o040000:
                        stack.append(path)
                        folders.append(path)
                    else:
                        unlink(path)
                except:  # noqa: E722
                    exit_(119)
        while folders:  # a folder always comes after its parent: pop removes children first
            try:
                rmdir(folders.pop())
            except:  # noqa: E722
                exit_(119)

    def _arm(self):
        (exit_, write, getpid, stat, fopen, fread, fclose, rdonly, scan, getprofile, setprofile,
         gettrace, parent, plan_path, ns, snapshot, packages, multiarray, function_type, method_type,
         module_type, frozenset_, dict_, getattr_, count, profile, thread_starts, modules, str_type,
         list_type, type_, tuple_, getppid, freeze, allowed_files, guard_codes, sigmask, block, setmask,
         every_signal, vars_, builtin_type, dispatcher_type, ufunc_type) = self
        if getpid() == parent:
            return
        try:
            stat(plan_path)
        except:  # noqa: E722 - no plan: an ordinary fork, nothing to arm
            return
        # From here on nothing of the student's may run before the trap is set: every
        # signal waits (a handler would run unarmed: F_NOTIFY on the inputs folder
        # sends one when the hidden inputs arrive), and any failure ends the process
        # (an exception escaping an at-fork callback would leave the child unarmed).
        try:
            saved = sigmask(block, every_signal)
        except:  # noqa: E722
            exit_(117)
        try:
            if getppid() == parent:
                freeze()
        except:  # noqa: E722
            exit_(119)
        try:
            if gettrace() is not None:
                exit_(117)
            current = getprofile()
            if current is not None:
                # Forked from an armed process (the collector's child): already armed, and
                # setting it again would be refused. Anything else is a foreign profile.
                if current.__func__ is profile:
                    sigmask(setmask, saved)
                    return
                exit_(117)
            fd = fopen(plan_path, rdonly)
            chunks = []
            while True:
                chunk = fread(fd, 1 << 20)
                if not chunk:
                    break
                chunks.append(chunk)
            fclose(fd)
            text = b"".join(chunks).decode("utf-8").strip()
            plan = scan(text, 0)[0]
            functions = plan["functions"]
            numpy_names = dict_(snapshot)
            package_dirs = dict_(packages)
            # sys.modules and the namespace may hold keys of the student's with a str's hash:
            # a lookup there would call their __eq__ here, before the trap is set. Only
            # exact str keys are read, and compared as strings.
            loaded_modules = dict_()
            for key, value in modules.items():
                if type_(key) is str_type and type_(value) is module_type:
                    loaded_modules[key] = value
            namespace = dict_()
            for key, value in ns.items():
                if type_(key) is str_type:
                    namespace[key] = value
            entries = []
            seen_names = []
            graded = []
            for function, banned in functions.items():
                if type_(function) is not str_type or type_(banned) is not list_type:
                    exit_(117)
                names = []
                for written in banned:
                    if type_(written) is not str_type:
                        exit_(117)
                    name = ("numpy" + written[2:]) if (written == "np" or written.startswith("np.")) else written
                    names.append(name)
                    if name not in seen_names:
                        seen_names.append(name)
                value = namespace.get(function)
                graded.append((value.__code__ if type_(value) is function_type else None, frozenset_(names)))
            for name in seen_names:
                parts = name.split(".")
                codes = []
                pairs = []
                dirs = []
                cfuncs = []
                cmods = []
                target = None
                if parts[0] == "numpy" and numpy_names:
                    target = numpy_names.get(parts[1]) if parts[1:] else None
                    first = 2
                else:
                    target = loaded_modules.get(parts[0])
                    first = 1
                # What the walk reaches lives in namespaces the student can rewrite (sys.modules,
                # a package's dict): it only ever takes a real module from sys.modules, never
                # looks an attribute up on anything else, and checks a name's directory and
                # module prefix whatever it finds (an object put under a banned module's name
                # must not hide the module, nor run its code here, before the trap is set).
                leaves = (target,)
                prefix = ".".join(parts[:first])
                for part in parts[first:]:
                    prefix = prefix + "." + part
                    if type_(target) is module_type:
                        # Only what is loaded: getattr on a module runs its __getattr__,
                        # and scipy's imports a lazy submodule (scipy.signal) here, in the
                        # armed child, which the trap ends with 117 for an honest answer.
                        loaded = loaded_modules.get(prefix)
                        own = None
                        for key, value in vars_(target).items():
                            if type_(key) is str_type and key == part:
                                own = value
                        leaves = (loaded, own)
                        target = loaded if loaded is not None else own
                    else:
                        target = None
                        leaves = ()
                root = package_dirs.get(parts[0])
                if root is not None:
                    # A banned module, imported or not: its directory and its C functions' module.
                    dirs.append(root + "/" + "/".join(parts[1:]) + ("/" if parts[1:] else ""))
                cmods.append(name + ".")
                for leaf in leaves:
                    kind = type_(leaf)
                    if kind is function_type:
                        codes.append(leaf.__code__)
                    elif kind is builtin_type or kind is ufunc_type:
                        cfuncs.append(leaf)
                    elif kind is dispatcher_type:
                        cfuncs.append(leaf)
                        impl = getattr_(leaf, "_implementation", None)
                        if type_(impl) is function_type:
                            codes.append(impl.__code__)
                        elif type_(impl) is builtin_type:
                            cfuncs.append(impl)
                            impl_name = impl.__name__
                            if type_(impl_name) is str_type and multiarray:
                                pairs.append((impl_name, multiarray))
                entries.append((name, frozenset_(codes), frozenset_(pairs), tuple_(dirs), frozenset_(cfuncs),
                                tuple_(cmods)))
            state = (exit_, write, count, count(), tuple_(entries), tuple_(graded), thread_starts, type_, str_type,
                     allowed_files, guard_codes)
        except:  # noqa: E722 - an unreadable plan or a hostile namespace: refuse to collect
            try:
                write(2, b"cvc-guard: could not arm the guard\n")
            except:  # noqa: E722
                pass
            exit_(117)
        try:
            setprofile(method_type(profile, state))
            # Signals pending since the fork are delivered now, to handlers the trap sees.
            sigmask(setmask, saved)
        except:  # noqa: E722
            exit_(117)

    watched = frozenset({
        "sys.setprofile", "sys.settrace", "os.fork", "os.forkpty", "os.kill", "os.killpg",
        "signal.pthread_kill", "subprocess.Popen", "os.system", "os.exec", "os.posix_spawn",
        "os.spawn", "os.startfile", "pty.spawn", "gc.get_objects", "gc.get_referrers",
        "gc.get_referents", "sys._current_frames", "code.__new__", "marshal.loads", "marshal.load",
        "pickle.find_class", "object.__setattr__", "exec", "compile", "_thread.start_new_thread",
        "function.__new__", "open", "import", "cpython.PyInterpreterState_New",
    })
    # Refused everywhere: finding the guard's objects, or building a code object or
    # function by hand (a clone of a banned function's code would not be recognised).
    gc_events = frozenset({"gc.get_objects", "gc.get_referrers", "gc.get_referents",
                           "code.__new__", "function.__new__"})
    spawn_events = frozenset({"subprocess.Popen", "os.system", "os.exec", "os.posix_spawn", "os.spawn",
                              "os.startfile", "pty.spawn"})
    kill_events = frozenset({
        "sys.settrace", "subprocess.Popen", "os.system", "os.exec", "os.posix_spawn", "os.spawn",
        "os.startfile", "pty.spawn", "gc.get_objects", "gc.get_referrers", "gc.get_referents",
        "sys._current_frames", "code.__new__", "marshal.loads", "marshal.load", "pickle.find_class",
        "_thread.start_new_thread", "function.__new__",
    })
    code_type = type(_cvc_install_guard.__code__)
    forbidden_modules = frozenset({
        "_ctypes", "_ctypes_test", "_testcapi", "_testinternalcapi", "_testbuffer", "_testclinic",
        "_testimportmultiple", "_testmultiphase", "_xxsubinterpreters", "_xxinterpchannels", "_xxtestfuzz",
        "_posixsubprocess", "_interpreters", "_interpchannels", "_interpqueues", "cffi", "_cffi_backend",
    })
    # Files whose code may run: the installation, cells, the release's helpers, and
    # the cell this guard came in (named before cells were renamed).
    allowed_files = (trusted + ("<", "/cvc-cells/", _cvc_install_guard.__code__.co_filename)
                     + ((str(work_dir).rstrip("/") + "/",) if work_dir else ()))
    hook_state = (watched, posix._exit, posix.write, posix.getpid, posix.getppid, posix.stat,
                  sys.getprofile, int(parent_pid), str(plan_path), PermissionError, gc_events,
                  kill_events, trusted, posix.open, posix.read, posix.close, posix.O_RDONLY, code_type,
                  type, str, bytes, spawn_events, int, allowed_files, forbidden_modules, posix.lstat,
                  _bad_import)
    thread_starts = frozenset({_thread.start_new_thread})
    import signal
    import time
    freeze_state = (posix._exit, posix.getpid, posix.kill, posix.listdir, posix.lstat, posix.unlink,
                    posix.rmdir, posix.open, posix.read, posix.close, posix.O_RDONLY, time.sleep,
                    int(parent_pid), str(answers_dir), bool(whole_box), signal.SIGSTOP, posix.stat,
                    str(plan_path).rpartition("/")[0] + "/frozen")
    type_guard_none = type(None)  # no numpy: no dispatcher or ufunc type to recognise
    arm_state = (posix._exit, posix.write, posix.getpid, posix.stat, posix.open, posix.read, posix.close,
                 posix.O_RDONLY, JSONDecoder().scan_once, sys.getprofile, sys.setprofile, sys.gettrace,
                 int(parent_pid), str(plan_path), globals(), snapshot, packages, str(multiarray),
                 types.FunctionType, types.MethodType, types.ModuleType, frozenset, dict, getattr,
                 _thread._count, _profile, thread_starts, sys.modules, str, list, type, tuple, posix.getppid,
                 types.MethodType(_freeze, freeze_state), allowed_files,
                 # The guard's own functions were compiled before cells were renamed.
                 frozenset({_hook.__code__, _profile.__code__, _arm.__code__, _freeze.__code__}),
                 signal.pthread_sigmask, signal.SIG_BLOCK, signal.SIG_SETMASK, frozenset(signal.valid_signals()), vars,
                 type(len), type(numpy.histogram) if numpy is not None else type_guard_none,
                 numpy.ufunc if numpy is not None else type_guard_none)
    sys.addaudithook(types.MethodType(_hook, hook_state))
    os.register_at_fork(after_in_child=types.MethodType(_arm, arm_state))
    globals().pop("_cvc_install_guard", None)
    globals().pop("_cvc_no_exec", None)  # when it was not needed (no sandbox)
