"""Calls between compiled kernels through addresses, so each kernel compiles once.

Numba links a jitted callee into its caller's LLVM module and optimises the
whole module again, at every level of the call chain: a kernel four calls
deep is optimised five times, and the tile kernel took minutes to build
from an empty cache.  The stages called once per batch of fragments or per
draw gain nothing from being inlined into their caller, so they are called
through their address instead: the callee is compiled and cached on its
own, the caller only declares its signature.

A :class:`KernelSignature` fixes a stage's argument types; its
:meth:`~KernelSignature.address` compiles a dispatcher for them (lazily, on
first use) and returns the entry point; the caller receives the address as
an ``int64`` and calls ``sig.call(address)(args...)`` (Numba's own calling
convention, so exceptions and arrays pass as in a direct call).  The
addresses are process-local and never enter a cached kernel: they are
arguments.
"""

from __future__ import annotations

import contextlib
import gc
import warnings

from llvmlite import ir
from numba import types
from numba.core import cgutils, errors, sigutils
from numba.experimental.function_type import _get_jit_address
from numba.extending import intrinsic

# Calls through a first-class function are "experimental" to Numba; the
# feature used here (call a compiled function by its address) is stable.
warnings.filterwarnings("ignore", message="First-class function type feature is experimental",
                        category=errors.NumbaExperimentalFeatureWarning)


#: Options for private kernels (``_name``) only ever called from other kernels:
#: Numba then builds neither the CPython wrapper (argument unboxing, about a
#: sixth of a small kernel's compile time) nor the C-callable wrapper.  Such a
#: kernel cannot be called from Python (it would crash), so public names keep
#: their wrappers.
INTERNAL = {"no_cpython_wrapper": True, "no_cfunc_wrapper": True}


#: ``guard(name, compile)``, when set, runs every stage's first compile in this
#: process (``compile()``): pipeline/prefetch.py shares them with a helper
#: process on an empty cache.
COMPILE_GUARD = None


class KernelSignature:
    """The argument types of a stage called through its address.

    Parameters
    ----------
    name : str
        What the stage is (for messages).
    signature : numba Signature
        Return and argument types, exactly as the caller passes them.
    """

    def __init__(self, name: str, signature):
        self.name = name
        self.signature = signature
        self.function_type = types.FunctionType(signature)
        self._addresses = {}
        self.call = _address_cast(self.function_type)

    @classmethod
    def parse(cls, name: str, text: str) -> "KernelSignature":
        """A signature from Numba's signature notation, e.g. ``"int64(float32[:, ::1])"``."""
        args, ret = sigutils.normalize_signature(text)
        return cls(name, ret(*args))

    def address(self, dispatcher) -> int:
        """The entry point of ``dispatcher`` compiled for this signature (compiled once)."""
        addr = self._addresses.get(dispatcher)
        if addr is None:
            if not hasattr(dispatcher, "compile"):
                raise RuntimeError(f"texgl: the {self.name} kernel is not compiled: texgl needs "
                                   "Numba's JIT (is NUMBA_DISABLE_JIT set?)")
            def build():
                with collector_paused():
                    dispatcher.compile(self.signature.args)
            if COMPILE_GUARD is None:
                build()
            else:
                COMPILE_GUARD(self.name, build)
            addr = _get_jit_address(dispatcher, self.signature)
            if addr <= 0:
                raise RuntimeError(f"texgl: no entry point for the {self.name} kernel")
            self._addresses[dispatcher] = addr
        return addr


@contextlib.contextmanager
def collector_paused():
    """Python's cyclic garbage collector off for a compile (and on again after).

    Numba's compiler makes millions of short-lived objects; the collector's
    passes over them are about 4% of a cold compile.  What they would free
    is freed at the next collection after the compile.
    """
    was_on = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_on:
            gc.enable()


def _address_cast(fty):
    """An intrinsic turning an int64 entry point into a callable of type ``fty``."""

    @intrinsic
    def call(typingctx, address):
        if not isinstance(address, types.Integer):
            return None

        def codegen(context, builder, signature, args):
            # An entry point not filled in yet (0) raises instead of calling
            # through Numba's fallback, which would wait for the GIL forever in
            # a nogil kernel.
            with cgutils.if_unlikely(builder, cgutils.is_null(builder, args[0])):
                context.call_conv.return_user_exc(
                    builder, RuntimeError, ("texgl: a kernel was called before it was linked",))
            fn = cgutils.create_struct_proxy(fty)(context, builder)
            voidptr = context.get_value_type(types.voidptr)
            fn.c_addr = ir.Constant(voidptr, None)
            fn.py_addr = ir.Constant(voidptr, None)
            fn.jit_addr = builder.inttoptr(args[0], voidptr)
            return fn._getvalue()

        return fty(address), codegen

    return call
