#!/usr/bin/env python3
"""No reliance on undefined NaN behaviour: every min, max, clamp, step and smoothstep in the shaders
(and fmin, fmax, min3, max3, mid3 where they appear) has operands proven not NaN, or a person's
written reason, or an entry on the pending list.

  nan_guard_check.py [SOURCE_ROOT] [--pending FILE] [--verbose]
  nan_guard_check.py [SOURCE_ROOT] --self-test

GLSL leaves these functions undefined for a NaN operand, and devices differ: lavapipe drops a NaN
in clamp, and min(NaN, 65504) gives 65504 on an NVIDIA H200. A NaN that meets one of them is then
neither a NaN the tone map paints magenta nor a zero, but whatever the device makes of it. The
check reads every shader under SOURCE_ROOT/shaders (*.vert, *.frag, *.comp and include/*.glsl, with
shared.h for the layouts), decides for each such call whether every argument is provably not NaN,
and otherwise reports FILE:LINE, the call, and where the NaN may come from.

The rule set. A value is an interval per vector component, a flag for "may be NaN" with the reason,
and a flag for "0 may be -0". A value is NaN-free only where these rules show it, never by default:

1. Literals and constants are their value. Integer and bool values are never NaN (min of two ints
   is defined), and a float converted from one is finite and never -0.
2. Inputs may be NaN: shader inputs, uniform, push-constant and storage-buffer members,
   specialization constants of float type, texture and image reads, a float made from bits. The
   host may validate them, but the shader cannot see it: a site that relies on it carries an
   annotation saying so (rule 8).
3. Arithmetic is followed exactly, in the precision of its operands (float, or float16 for
   float16_t): + - * rounded outward to the type's grid, / with 3 ULP, transcendentals with a
   margin; beyond the largest finite value a result is infinite, below the smallest normal it may
   flush to 0. An operation makes a NaN where its intervals allow one: inf - inf, 0 * inf, 0 / 0
   (a divisor that may be 0 or a flushed denormal, a dividend that may be 0), inf / inf or inf / x
   for |x| > 2^126 (2^14 in fp16: a device may divide as x * (1 / y)), sqrt, log or pow of a value
   that may be negative, pow(0, y <= 0) and the rest of exp2(y * log2(x)), acos or asin outside
   [-1, 1], atan(0, 0), sin or cos of inf, normalize of a vector that may be 0 or overflow, ldexp
   that may overflow. x * x and dot(x, x) are squares (never 0 * inf); mix(x, y, a) is checked in
   both forms a device may compute; x / +0 is +inf, x / -0 -inf.
4. finiteOr(x, v) (include/finite.glsl) is taken at its word: x with a NaN replaced by v and an
   infinity by the largest float, so finite. Its body and every other function are checked as
   written; no other function is trusted.
5. Tests: where allFinite(v), isFiniteValue(x), BRDF_IS_FINITE(x) or BRDF_ALL_FINITE(v) holds (past
   an `if` that returns, discards, breaks or continues when it fails, in the branch it guards, on
   the right of `&&`, in the arm of `?:`, or through a `const bool` that holds such a test, as
   long as nothing it reads is assigned again), that variable or member path is finite. isnan()
   and isinf() are no test: a compiler may fold them to false (docs/numerics.md). A comparison
   narrows the range of a value already proven not NaN (x < c and the like, integers too), never
   the NaN flag itself: `x > 0.0 ? x : 0.0` is no guard under the no-NaN licence.
6. Variables, assignments, branches and loops are followed through each function (a join where
   paths meet, a loop to its fixed point with widening). Each function is checked once for every
   distinct set of arguments a call in the shaders passes it (a function no shader calls gets NaN
   parameters); a call's result and out parameters are its body evaluated on its arguments; what
   the caller has shown of read-only globals (push.samples >= 1 in a loop over it) holds in the
   callee. Both arms of an #if are followed, with every definition of a macro, except for macros
   in KNOWN_MACROS, read as the renderer builds the shaders (BRDF_GUARDS 1: bench/guard_cost.py's
   BRDF_GUARDS 0 drops every guard on purpose). A file included twice by one file
   (brdf_functions.glsl, once per precision) is read once per #include and #if arm with the macros
   in effect there, and a call within it stays in its own reading. A function-like macro is
   expanded where it is used: a min inside one is reported at the use.
7. A reported call's result is taken as guarded (finite), so that one NaN source is reported once,
   where it first meets such a call; on a nan-unguarded line it stays possibly NaN.
8. Annotations, each with a reason that must not be empty. `// nan-safe: REASON` on a call's line
   (or in the comment lines directly above it) states why its operands cannot be NaN where these
   rules cannot see it. On a line that declares, assigns or returns a value it vouches for the
   value instead, `// nan-safe in [LO, HI]: REASON` for its range too, so that the reason stands
   once where the value is made. `// nan-unguarded: REASON` marks a call left undefined on purpose
   (the guide's code, transcribed as written, whose NaNs the numerics harness counts). An
   annotation that nothing needs is stale. The count of each kind is printed.
9. Pending: tests/data/nan_guard_pending.txt holds findings in files that cannot be changed for now,
   one `FILE:LINE: `CALL`: REASON` a line; they do not fail the check. An entry follows its call if
   the line moves (and says so); an entry that matches no finding fails, so the list only shrinks.

The check fails on any other finding, and on a stale or reasonless annotation or pending entry.
--self-test plants unguarded calls, removed guards and broken annotations into copies of the
shaders and fails unless each is reported, and unless the copy with nothing planted passes.
"""
import fractions
import math
import os
import re
import shutil
import struct
import sys
import tempfile

INF = math.inf
Q = fractions.Fraction

# ---------------------------------------------------------------------------------------------
# Floating-point grids: float32 ('f') and float16 ('h').
LIMITS = {"f": (3.4028234663852886e38, 1.1754943508222875e-38, "<f", "<I", 2.0**126),
          "h": (65504.0, 6.103515625e-05, "<e", "<H", 2.0**14)}


def grid_nearest(d, kind):
    fmt = LIMITS[kind][2]
    return struct.unpack(fmt, struct.pack(fmt, d))[0]


def grid_next(f, kind, up):
    _, _, fmt, ifmt, _ = LIMITS[kind]
    if f == 0:
        b = 1
        v = struct.unpack(fmt, struct.pack(ifmt, b))[0]
        return v if up else -v
    b = struct.unpack(ifmt, struct.pack(fmt, f))[0]
    b = b + 1 if (f > 0) == up else b - 1
    return struct.unpack(fmt, struct.pack(ifmt, b))[0]


def to_grid(x, kind, up):
    """x (a Fraction or a float, maybe infinite) rounded up or down to the grid of `kind`."""
    if isinstance(x, float):
        if math.isinf(x):
            return x
        if x == 0:
            return 0.0
    fmax = LIMITS[kind][0]
    if x > fmax:
        return INF if up else fmax
    if x < -fmax:
        return -fmax if up else -INF
    f = grid_nearest(float(x), kind)
    fx = Q(f)
    xq = Q(x) if isinstance(x, float) else x
    if up and fx < xq:
        f = grid_next(f, kind, True)
    if not up and fx > xq:
        f = grid_next(f, kind, False)
    return f + 0.0


class I:
    """An interval [lo, hi] of the values that are not NaN, whether NaN is possible (and why), and
    whether 0 in it may be -0 (by default whenever it holds 0: x / -0 is -inf, not +inf)."""
    __slots__ = ("lo", "hi", "nan", "why", "nz")

    def __init__(self, lo, hi, nan=False, why=None, nz=None):
        self.lo, self.hi, self.nan, self.why = lo, hi, nan, why
        self.nz = (lo <= 0 <= hi) if nz is None else (nz and lo <= 0 <= hi)

    def key(self):
        return (self.lo, self.hi, self.nan, self.nz)


def top(why):
    return I(-INF, INF, True, why)


def finish(lo, hi, kind, ulps=0):
    """Outward rounding of exact (or double) bounds to the grid, k ULPs of slack, flushing."""
    if kind not in LIMITS:
        kind = "f"
    tiny = LIMITS[kind][1]
    lo2, hi2 = to_grid(lo, kind, False), to_grid(hi, kind, True)
    for _ in range(ulps):
        if lo2 != 0 and not math.isinf(lo2):
            n = grid_next(lo2, kind, False)
            lo2 = n if (n > 0) == (lo2 > 0) or n == 0 else lo2
        if hi2 != 0 and not math.isinf(hi2):
            n = grid_next(hi2, kind, True)
            hi2 = n if (n > 0) == (hi2 > 0) or n == 0 else hi2
    if 0 < lo2 < tiny:
        lo2 = 0.0
    if -tiny < hi2 < 0:
        hi2 = 0.0
    return lo2 + 0.0, hi2 + 0.0


def ex(x):
    return x if (isinstance(x, float) and math.isinf(x)) else Q(x)


INT_RANGE = {"i": (-2147483648.0, 2147483647.0), "u": (0.0, 4294967295.0), "b": (0.0, 1.0)}
FLOATS = ("f", "h")


class V:
    """A value: kind f (float), h (float16 / real), i, u, b, s (struct), o (opaque), v (void);
    shape scalar, vec, mat (comps: one interval for every element), array (elem), struct."""
    __slots__ = ("kind", "shape", "comps", "width", "elem", "sname")

    def __init__(self, kind, shape, comps, width=1, elem=None, sname=None):
        self.kind, self.shape, self.comps, self.width, self.elem, self.sname = kind, shape, comps, width, elem, sname

    def nan(self):
        if self.shape == "array":
            return self.elem.nan()
        return any(c.nan for c in self.comps)

    def why(self):
        if self.shape == "array":
            return self.elem.why()
        for c in self.comps:
            if c.nan:
                return c.why
        return None

    def key(self):
        return (self.kind, self.shape, self.width, self.sname, tuple(c.key() for c in self.comps),
                self.elem.key() if isinstance(self.elem, V) else id(self.elem))


def scalar(kind, lo, hi, nan=False, why=None, nz=None):
    return V(kind, "scalar", [I(lo, hi, nan, why, nz)])


def boolv():
    return scalar("b", 0.0, 1.0)


VOID = V("v", "scalar", [I(0.0, 0.0)])

# ---------------------------------------------------------------------------------------------
# Types.
TYPES = {"void": ("v", "scalar", 1), "bool": ("b", "scalar", 1), "int": ("i", "scalar", 1),
         "uint": ("u", "scalar", 1), "float": ("f", "scalar", 1), "double": ("f", "scalar", 1),
         "float16_t": ("h", "scalar", 1), "int16_t": ("i", "scalar", 1), "uint16_t": ("u", "scalar", 1),
         "int64_t": ("i", "scalar", 1), "uint64_t": ("u", "scalar", 1), "float32_t": ("f", "scalar", 1)}
for _n in (2, 3, 4):
    TYPES[f"vec{_n}"] = ("f", "vec", _n)
    TYPES[f"dvec{_n}"] = ("f", "vec", _n)
    TYPES[f"f16vec{_n}"] = ("h", "vec", _n)
    TYPES[f"ivec{_n}"] = ("i", "vec", _n)
    TYPES[f"uvec{_n}"] = ("u", "vec", _n)
    TYPES[f"bvec{_n}"] = ("b", "vec", _n)
    TYPES[f"mat{_n}"] = ("f", "mat", _n)
    TYPES[f"dmat{_n}"] = ("f", "mat", _n)
    TYPES[f"f16mat{_n}"] = ("h", "mat", _n)
    for _m in (2, 3, 4):
        TYPES[f"mat{_n}x{_m}"] = ("f", "mat", _n)
OPAQUE = re.compile(r"^(u|i)?(sampler|image|texture)(1D|2D|3D|Cube|Buffer|2DRect)(MS)?(Array)?(Shadow)?$"
                    r"|^sampler(Shadow)?$|^(u|i)?subpassInput(MS)?$")
QUALIFIERS = {"const", "uniform", "buffer", "in", "out", "inout", "readonly", "writeonly", "coherent", "volatile",
              "restrict", "flat", "smooth", "noperspective", "centroid", "sample", "patch", "precise", "highp",
              "mediump", "lowp", "shared", "invariant", "attribute", "varying"}
TARGETS = {"min", "max", "clamp", "step", "smoothstep", "fmin", "fmax", "min3", "max3", "mid3"}
FINITE_TESTS = {"allFinite", "isFiniteValue", "BRDF_IS_FINITE", "BRDF_ALL_FINITE"}
SWIZ = {c: i for i, c in enumerate("xyzw")}
SWIZ.update({c: i for i, c in enumerate("rgba")})
SWIZ.update({c: i for i, c in enumerate("stpq")})
GL_BUILTINS = {"gl_GlobalInvocationID": "uvec3", "gl_LocalInvocationID": "uvec3", "gl_WorkGroupID": "uvec3",
               "gl_NumWorkGroups": "uvec3", "gl_WorkGroupSize": "uvec3", "gl_LocalInvocationIndex": "uint",
               "gl_VertexIndex": "int", "gl_InstanceIndex": "int", "gl_FrontFacing": "bool",
               "gl_SampleID": "int", "gl_PrimitiveID": "int"}

# ---------------------------------------------------------------------------------------------
# Lexing and preprocessing.
TOKEN = re.compile(r"""
  (?P<num>0[xX][0-9a-fA-F]+[uU]?|(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?(?:hf|HF|lf|LF|f|F|u|U)?)
 |(?P<id>[A-Za-z_]\w*)
 |(?P<op><<=|>>=|\+\+|--|&&|\|\||\^\^|==|!=|<=|>=|\+=|-=|\*=|/=|%=|&=|\|=|\^=|<<|>>|[-+*/%&|^!~<>=?:;,.(){}\[\]])
 |(?P<ws>\s+)
""", re.X)


class Tok:
    __slots__ = ("t", "s", "line")

    def __init__(self, t, s, line):
        self.t, self.s, self.line = t, s, line

    def __repr__(self):
        return f"{self.s}@{self.line}"


def split_comments(text):
    """(code lines, comments: line -> comment text, code_lines: set of lines with code)."""
    out, comments = [], {}
    i, n, line = 0, len(text), 1
    cur = []
    state = None
    while i < n:
        c = text[i]
        if state is None:
            if text.startswith("//", i):
                j = text.find("\n", i)
                j = n if j < 0 else j
                comments.setdefault(line, []).append(text[i + 2:j])
                i = j
                continue
            if text.startswith("/*", i):
                state = "block"
                i += 2
                continue
            if c == "\n":
                out.append("".join(cur))
                cur = []
                line += 1
            else:
                cur.append(c)
            i += 1
        else:
            if text.startswith("*/", i):
                state = None
                cur.append(" ")
                i += 2
                continue
            if c == "\n":
                out.append("".join(cur))
                cur = []
                line += 1
            i += 1
    out.append("".join(cur))
    return out, {k: " ".join(v) for k, v in comments.items()}


class Macro:
    def __init__(self, name, params, body, file, line):
        self.name, self.params, self.body, self.file, self.line = name, params, body, file, line


def lex_line(s, line, file):
    toks, pos = [], 0
    while pos < len(s):
        m = TOKEN.match(s, pos)
        if not m:
            raise SyntaxError(f"{file}:{line}: cannot read {s[pos:pos + 20]!r}")
        pos = m.end()
        if m.lastgroup != "ws":
            toks.append(Tok(m.lastgroup, m.group(), line))
    return toks


# Macros whose value the check takes as the renderer and the numerics harness build the shaders:
# BRDF_GUARDS 0 is bench/guard_cost.py's build with every guard compiled out, on purpose.
KNOWN_MACROS = {"BRDF_GUARDS": 1}


def known_condition(word, rest):
    """The value of an #if, #ifdef or #ifndef that depends only on KNOWN_MACROS, else None."""
    rest = rest.split("//")[0].strip()
    if word in ("ifdef", "ifndef"):
        if rest not in KNOWN_MACROS:
            return None
        return word == "ifdef"
    expr = re.sub(r"defined\s*\(\s*(\w+)\s*\)|defined\s+(\w+)",
                  lambda m: "1" if (m.group(1) or m.group(2)) in KNOWN_MACROS else "?", rest)
    expr = re.sub(r"[A-Za-z_]\w*", lambda m: str(KNOWN_MACROS[m.group()]) if m.group() in KNOWN_MACROS else "?", expr)
    if "?" in expr or not re.fullmatch(r"[\d\s()!&|<>=+-]*", expr):
        return None
    expr = expr.replace("&&", " and ").replace("||", " or ")
    expr = re.sub(r"!(?!=)", " not ", expr)
    try:
        return bool(eval(expr, {"__builtins__": {}}))  # digits and operators only
    except SyntaxError:
        return None


def preprocess(rel, text, drop_cplusplus=False):
    """Tokens (with PPIF/PPELSE/PPEND markers), macros, includes, comments, lines that hold code."""
    lines, comments = split_comments(text)
    toks, macros, includes, events = [], [], [], []
    code_lines = set()
    stack = []  # per open conditional: decided by KNOWN_MACROS (and which arm is active), or both arms
    i = 0
    while i < len(lines):
        s = lines[i]
        lineno = i + 1
        while s.rstrip().endswith("\\") and i + 1 < len(lines):
            i += 1
            s = s.rstrip()[:-1] + " " + lines[i]
        i += 1
        st = s.strip()
        dropped = any(not e["active"] for e in stack)
        if st.startswith("#"):
            d = st[1:].strip()
            word = re.match(r"\w*", d).group()
            rest = d[len(word):].strip()
            if word in ("if", "ifdef", "ifndef"):
                val = known_condition(word, rest)
                if drop_cplusplus and rest == "__cplusplus" and word in ("ifdef", "if"):
                    val = False
                if val is None:  # both arms are followed
                    stack.append({"known": False, "active": True, "extra": 0})
                    if not dropped:
                        toks.append(Tok("pp", "PPIF", lineno))
                        events.append(("if", None))
                else:
                    stack.append({"known": True, "active": val, "taken": val})
            elif word == "elif":
                top_ = stack[-1]
                if top_["known"]:
                    val = known_condition("if", rest)
                    if val is None:
                        raise SyntaxError(f"{rel}:{lineno}: #elif this check cannot decide after one it can")
                    top_["active"] = val and not top_["taken"]
                    top_["taken"] = top_["taken"] or val
                else:
                    if not dropped:
                        toks.append(Tok("pp", "PPELSE", lineno))
                        toks.append(Tok("pp", "PPIF", lineno))
                        events.append(("else", None))
                        events.append(("if", None))
                    top_["extra"] += 1
            elif word == "else":
                top_ = stack[-1]
                if top_["known"]:
                    top_["active"] = not top_["taken"]
                elif not any(not e["active"] for e in stack[:-1]):
                    toks.append(Tok("pp", "PPELSE", lineno))
                    events.append(("else", None))
            elif word == "endif":
                top_ = stack.pop()
                if not top_["known"] and not any(not e["active"] for e in stack):
                    n_end = 1 + top_["extra"]
                    toks.extend(Tok("pp", "PPEND", lineno) for _ in range(n_end))
                    events.extend(("endif", None) for _ in range(n_end))
            elif dropped:
                pass
            elif word == "define":
                m = re.match(r"(\w+)(\(([^)]*)\))?\s*(.*)$", rest)
                params = None
                if m.group(2) is not None:
                    params = [p.strip() for p in m.group(3).split(",") if p.strip()]
                macros.append(Macro(m.group(1), params, lex_line(m.group(4), lineno, rel), rel, lineno))
                events.append(("define", macros[-1]))
            elif word == "undef":
                events.append(("undef", rest.split()[0] if rest else ""))
            elif word == "include":
                m = re.match(r'"([^"]+)"', rest)
                if m:
                    includes.append(m.group(1))
                    events.append(("include", m.group(1)))
            continue
        if dropped:
            continue
        t = lex_line(s, lineno, rel)
        if t:
            code_lines.add(lineno)
        toks.extend(t)
    if drop_cplusplus:  # a header shared with C++: only its declarations matter
        toks = [t for t in toks if t.t != "pp"]
    return toks, macros, includes, comments, code_lines, events


# ---------------------------------------------------------------------------------------------
# Syntax.
class Node:
    __slots__ = ("k", "a", "line", "text")

    def __init__(self, k, a, line, text=""):
        self.k, self.a, self.line, self.text = k, a, line, text


def detok(toks):
    out = ""
    prev, prev_unary = None, False
    for t in toks:
        s = t.s
        if prev is not None:
            glue = (s in (")", "]", ",", ".", ";") or prev.s in ("(", "[", ".", "!", "~")
                    or (s in ("(", "[") and prev.t == "id") or (s in ("++", "--") and prev.t == "id")
                    or (prev.s in ("-", "+") and prev_unary))
            if not glue:
                out += " "
        prev_unary = t.s in ("-", "+") and (prev is None or prev.t == "op" and prev.s not in (")", "]"))
        out += s
        prev = t
    return out


class ParseError(Exception):
    pass


class Program:
    """Everything the files declare: macros, structs, globals and functions, per file."""

    def __init__(self):
        self.macros = {}       # name -> [Macro]
        self.structs = {}      # name -> [(member, typename, array?)]
        self.files = {}        # rel -> FileInfo
        self.type_alias = {}   # macro name -> type name (the stricter precision)
        self.qual_macros = set()


class FileInfo:
    def __init__(self, rel):
        self.rel = rel
        self.globals = {}      # name -> (typename, array, init Node or None, const?, origin)
        self.functions = []    # Func
        self.includes = []
        self.comments = {}
        self.code_lines = set()
        self.tokens = []


class Func:
    def __init__(self, name, rtype, params, body, file, line, instance=None):
        self.name, self.rtype, self.params, self.body, self.file, self.line = name, rtype, params, body, file, line
        self.instance = instance  # which reading of a file read once per #include


class Parser:
    def __init__(self, prog, toks, file, expanding=(), macros=None, alias=None, instance=None):
        self.p, self.toks, self.i, self.file, self.expanding = prog, toks, 0, file, expanding
        self.instance = instance
        self.macros = prog.macros if macros is None else macros
        self.alias = prog.type_alias if alias is None else alias

    def sub(self, toks, name):
        return Parser(self.p, toks, self.file, self.expanding + (name,), self.macros, self.alias)

    # token helpers
    def peek(self, k=0):
        j = self.i + k
        return self.toks[j] if j < len(self.toks) else Tok("eof", "", self.toks[-1].line if self.toks else 0)

    def next(self):
        t = self.peek()
        self.i += 1
        return t

    def at(self, s, k=0):
        return self.peek(k).s == s

    def expect(self, s):
        t = self.next()
        if t.s != s:
            raise ParseError(f"{self.file}:{t.line}: expected {s!r}, found {t.s!r}")
        return t

    def skip_pp(self):
        while self.peek().t == "pp":
            self.i += 1

    def is_type(self, s):
        return (s in TYPES or s in self.p.structs or s in self.alias or OPAQUE.match(s) is not None)

    # top level
    def top(self, info):
        while self.peek().t != "eof":
            self.skip_pp()
            if self.peek().t == "eof":
                break
            t = self.peek()
            if t.s == ";":
                self.i += 1
                continue
            if t.s == "struct":
                self.i += 1
                name = self.next().s
                self.expect("{")
                self.p.structs[name] = self.members("}")
                while not self.at(";"):
                    self.i += 1
                self.i += 1
                continue
            quals = set()
            while True:
                t = self.peek()
                if t.s == "layout":
                    self.i += 1
                    self.skip_parens()
                elif t.s in QUALIFIERS or t.s in self.p.qual_macros:
                    quals.add(t.s)
                    self.i += 1
                else:
                    break
            if self.at(";"):
                self.i += 1
                continue
            if self.peek().t == "id" and self.at("{", 1):  # an interface block
                bname = self.next().s
                self.expect("{")
                members = self.members("}")
                inst = None
                if self.peek().t == "id":
                    inst = self.next().s
                    while self.at("["):
                        self.skip_brackets()
                self.expect(";")
                origin = "uniform" if "uniform" in quals else "buffer" if "buffer" in quals else "block"
                if inst:
                    self.p.structs[bname] = members
                    info.globals[inst] = (bname, False, None, False, origin)
                else:
                    for (m, ty, arr) in members:
                        info.globals[m] = (ty, arr, None, False, origin)
                continue
            ty = self.typename()
            name_t = self.next()
            if self.at("("):
                params = self.params()
                if self.at("{"):
                    body = self.block()
                    info.functions.append(Func(name_t.s, ty, params, body, self.file, name_t.line, self.instance))
                else:
                    self.expect(";")
                continue
            self.i -= 1
            for (name, arr, init) in self.declarators():
                origin = "const" if "const" in quals else ("input" if quals & ({"in", "sample"} | self.p.qual_macros)
                                                          else "output" if "out" in quals else "global")
                info.globals[name] = (ty, arr, init, "const" in quals, origin)

    def skip_parens(self):
        self.expect("(")
        depth = 1
        while depth:
            t = self.next()
            depth += t.s == "("
            depth -= t.s == ")"

    def skip_brackets(self):
        self.expect("[")
        depth = 1
        while depth:
            t = self.next()
            depth += t.s == "["
            depth -= t.s == "]"

    def typename(self):
        t = self.next()
        if t.s in self.alias:
            return self.alias[t.s]
        return t.s

    def members(self, end):
        out = []
        while not self.at(end):
            self.skip_pp()
            if self.at(end):
                break
            while self.peek().s in QUALIFIERS or self.peek().s == "layout":
                if self.next().s == "layout":
                    self.i -= 0
                    self.skip_parens()
            ty = self.typename()
            while True:
                name = self.next().s
                arr = False
                while self.at("["):
                    self.skip_brackets()
                    arr = True
                out.append((name, ty, arr))
                if self.at(","):
                    self.i += 1
                    continue
                break
            self.expect(";")
        self.expect(end)
        return out

    def params(self):
        self.expect("(")
        out = []
        while not self.at(")"):
            quals = set()
            while self.peek().s in QUALIFIERS:
                quals.add(self.next().s)
            ty = self.typename()
            if ty == "void" and self.at(")"):
                break
            name = self.next().s if self.peek().t == "id" else None
            arr = False
            while self.at("["):
                self.skip_brackets()
                arr = True
            mode = "inout" if "inout" in quals else "out" if "out" in quals else "in"
            out.append((mode, ty, name, arr))
            if self.at(","):
                self.i += 1
        self.expect(")")
        return out

    def declarators(self):
        out = []
        while True:
            name = self.next().s
            arr = False
            while self.at("["):
                self.skip_brackets()
                arr = True
            init = None
            if self.at("="):
                self.i += 1
                init = self.assign()
            out.append((name, arr, init))
            if self.at(","):
                self.i += 1
                continue
            break
        self.expect(";")
        return out

    # statements
    def block(self):
        line = self.expect("{").line
        stmts = []
        while not self.at("}"):
            stmts.append(self.stmt())
        self.expect("}")
        return Node("block", stmts, line)

    def pp_branch(self):
        line = self.next().line
        arms, cur = [], []
        while True:
            t = self.peek()
            if t.s == "PPELSE" and t.t == "pp":
                self.i += 1
                arms.append(Node("seq", cur, line))
                cur = []
            elif t.s == "PPEND" and t.t == "pp":
                self.i += 1
                arms.append(Node("seq", cur, line))
                break
            elif t.t == "eof":
                raise ParseError(f"{self.file}:{line}: #if without #endif")
            else:
                cur.append(self.stmt())
        if len(arms) == 1:
            arms.append(Node("seq", [], line))
        return Node("ppif", arms, line)

    def looks_like_decl(self):
        k = 0
        while self.peek(k).s in QUALIFIERS:
            k += 1
        t = self.peek(k)
        if not (t.t == "id" and self.is_type(t.s)):
            return False
        n = self.peek(k + 1)
        return n.t == "id"

    def stmt(self):
        t = self.peek()
        if t.t == "pp" and t.s == "PPIF":
            return self.pp_branch()
        if t.t == "pp":
            raise ParseError(f"{self.file}:{t.line}: #else or #endif that splits a statement")
        if t.s == "{":
            return self.block()
        if t.s == "if":
            self.i += 1
            self.expect("(")
            c = self.expr()
            self.expect(")")
            th = self.stmt()
            el = None
            if self.at("else"):
                self.i += 1
                el = self.stmt()
            return Node("if", (c, th, el), t.line)
        if t.s == "for":
            self.i += 1
            self.expect("(")
            init = None
            if not self.at(";"):
                if self.looks_like_decl():
                    init = self.decl()
                else:
                    init = Node("expr", self.expr(), t.line)
                    self.expect(";")
            else:
                self.i += 1
            cond = None if self.at(";") else self.expr()
            self.expect(";")
            incr = None if self.at(")") else self.expr()
            self.expect(")")
            body = self.stmt()
            return Node("for", (init, cond, incr, body), t.line)
        if t.s == "while":
            self.i += 1
            self.expect("(")
            c = self.expr()
            self.expect(")")
            return Node("for", (None, c, None, self.stmt()), t.line)
        if t.s == "do":
            self.i += 1
            body = self.stmt()
            self.expect("while")
            self.expect("(")
            c = self.expr()
            self.expect(")")
            self.expect(";")
            return Node("do", (body, c), t.line)
        if t.s == "return":
            self.i += 1
            e = None if self.at(";") else self.expr()
            self.expect(";")
            return Node("return", e, t.line)
        if t.s in ("discard", "break", "continue"):
            self.i += 1
            self.expect(";")
            return Node(t.s, None, t.line)
        if t.s == ";":
            self.i += 1
            return Node("block", [], t.line)
        if t.s == "switch":
            raise ParseError(f"{self.file}:{t.line}: switch is not read by this check")
        if self.looks_like_decl():
            return self.decl()
        e = self.expr()
        self.expect(";")
        return Node("expr", e, t.line)

    def decl(self):
        line = self.peek().line
        quals = set()
        while self.peek().s in QUALIFIERS:
            quals.add(self.next().s)
        ty = self.typename()
        return Node("decl", (ty, self.declarators(), quals), line)

    # expressions
    def expr(self):
        return self.assign()

    def assign(self):
        start = self.i
        lhs = self.ternary()
        t = self.peek()
        if t.s in ("=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^="):
            self.i += 1
            rhs = self.assign()
            return Node("assign", (t.s, lhs, rhs), t.line, detok(self.toks[start:self.i]))
        return lhs

    def ternary(self):
        start = self.i
        c = self.binary(0)
        if self.at("?"):
            line = self.next().line
            a = self.assign()
            self.expect(":")
            b = self.assign()
            return Node("?:", (c, a, b), line, detok(self.toks[start:self.i]))
        return c

    PREC = [("||",), ("^^",), ("&&",), ("|",), ("^",), ("&",), ("==", "!="), ("<", ">", "<=", ">="), ("<<", ">>"),
            ("+", "-"), ("*", "/", "%")]

    def binary(self, level):
        if level == len(self.PREC):
            return self.unary()
        start = self.i
        left = self.binary(level + 1)
        while self.peek().t == "op" and self.peek().s in self.PREC[level]:
            op = self.next()
            right = self.binary(level + 1)
            left = Node("bin", (op.s, left, right), op.line, detok(self.toks[start:self.i]))
        return left

    def unary(self):
        t = self.peek()
        if t.t == "op" and t.s in ("-", "+", "!", "~", "++", "--"):
            start = self.i
            self.i += 1
            e = self.unary()
            return Node("un", (t.s, e), t.line, detok(self.toks[start:self.i]))
        return self.postfix()

    def postfix(self):
        start = self.i
        e = self.primary()
        while True:
            t = self.peek()
            if t.s == ".":
                self.i += 1
                m = self.next().s
                if self.at("(") and m == "length":
                    self.skip_parens()
                    e = Node("length", e, t.line, detok(self.toks[start:self.i]))
                else:
                    e = Node("member", (e, m), t.line, detok(self.toks[start:self.i]))
            elif t.s == "[":
                self.i += 1
                idx = self.expr()
                self.expect("]")
                e = Node("index", (e, idx), t.line, detok(self.toks[start:self.i]))
            elif t.s in ("++", "--"):
                self.i += 1
                e = Node("post", (t.s, e), t.line, detok(self.toks[start:self.i]))
            else:
                return e

    def args(self):
        self.expect("(")
        out = []
        while not self.at(")"):
            out.append(self.assign())
            if self.at(","):
                self.i += 1
        self.expect(")")
        return out

    def raw_args(self):
        self.expect("(")
        out, cur, depth = [], [], 0
        while True:
            t = self.next()
            if t.t == "eof":
                raise ParseError(f"{self.file}: unbalanced macro arguments")
            if t.s in ("(", "["):
                depth += 1
            elif t.s in (")", "]"):
                if depth == 0 and t.s == ")":
                    if cur or out:
                        out.append(cur)
                    return out
                depth -= 1
            elif t.s == "," and depth == 0:
                out.append(cur)
                cur = []
                continue
            cur.append(t)

    def primary(self):
        start = self.i
        t = self.next()
        if t.s == "(":
            e = self.expr()
            self.expect(")")
            return e
        if t.t == "num":
            return Node("num", t.s, t.line, t.s)
        if t.t != "id":
            raise ParseError(f"{self.file}:{t.line}: unexpected {t.s!r}")
        if t.s in ("true", "false"):
            return Node("bool", t.s == "true", t.line, t.s)
        name = t.s
        if name in self.macros and name not in self.expanding and name not in self.alias \
                and name not in FINITE_TESTS:
            return self.expand(name, t)
        if self.is_type(name) or name in self.alias:
            tyname = self.alias.get(name, name)
            if self.at("["):
                self.skip_brackets()
                a = self.args()
                return Node("arrayctor", (tyname, a), t.line, detok(self.toks[start:self.i]))
            if self.at("("):
                a = self.args()
                return Node("ctor", (tyname, a), t.line, detok(self.toks[start:self.i]))
        if self.at("("):
            a = self.args()
            return Node("call", (name, a), t.line, detok(self.toks[start:self.i]))
        return Node("name", name, t.line, name)

    def expand(self, name, t):
        defs = self.macros[name]
        alts = []
        if defs[0].params is None:
            for d in defs:
                body = [Tok(b.t, b.s, t.line) for b in d.body]
                alts.append(self.sub(body, name).sub_expr(d))
            return Node("alt", (name, alts), t.line, name)
        start = self.i - 1
        raw = self.raw_args()
        for d in defs:
            if d.params is None or len(d.params) != len(raw):
                continue
            body = []
            for b in d.body:
                if b.t == "id" and b.s in d.params:
                    body.append(Tok("op", "(", t.line))
                    body.extend(Tok(a.t, a.s, t.line) for a in raw[d.params.index(b.s)])
                    body.append(Tok("op", ")", t.line))
                else:
                    body.append(Tok(b.t, b.s, t.line))
            alts.append(self.sub(body, name).sub_expr(d))
        return Node("alt", (name, alts), t.line, detok(self.toks[start:self.i]))

    def sub_expr(self, d):
        if not self.toks:
            return Node("bool", True, d.line, "")
        e = self.expr()
        if self.peek().t != "eof":
            raise ParseError(f"{d.file}:{d.line}: macro {d.name} is not one expression")
        return e


# ---------------------------------------------------------------------------------------------
# Values of types.
def type_info(prog, ty):
    if ty in TYPES:
        return TYPES[ty]
    if ty in prog.type_alias:
        return TYPES[prog.type_alias[ty]]
    if ty in prog.structs:
        return ("s", "struct", 1)
    if OPAQUE.match(ty):
        return ("o", "scalar", 1)
    return None


def default_value(prog, ty, why, arr=False):
    info = type_info(prog, ty)
    if info is None:
        return V("f", "scalar", [top(why)])
    kind, shape, width = info
    if arr:
        return V(kind, "array", [], width, elem=default_value(prog, ty, why))
    if kind in FLOATS:
        n = width if shape == "vec" else 1
        return V(kind, shape, [top(why) for _ in range(n)], width)
    if kind in INT_RANGE:
        lo, hi = INT_RANGE[kind]
        n = width if shape == "vec" else 1
        return V(kind, shape, [I(lo, hi) for _ in range(n)], width)
    if kind == "s":
        return V("s", "struct", [I(0.0, 0.0, True, why)], sname=ty)
    return V(kind, "scalar", [I(0.0, 0.0)])


def join_i(a, b):
    return I(min(a.lo, b.lo), max(a.hi, b.hi), a.nan or b.nan, a.why if a.nan else b.why, a.nz or b.nz)


def agg(v):
    """One interval over every component."""
    if v.shape == "array":
        return agg(v.elem)
    c = v.comps[0]
    for d in v.comps[1:]:
        c = join_i(c, d)
    return c


def join(a, b):
    if a is None:
        return b
    if b is None:
        return a
    if a.shape == "array" or b.shape == "array":
        ea = a.elem if a.shape == "array" else a
        eb = b.elem if b.shape == "array" else b
        return V(a.kind, "array", [], a.width, elem=join(ea, eb))
    kind = a.kind if a.kind == b.kind else ("h" if "h" in (a.kind, b.kind) else
                                            "f" if "f" in (a.kind, b.kind) else a.kind)
    if len(a.comps) == len(b.comps) and a.shape == b.shape:
        return V(kind, a.shape, [join_i(x, y) for x, y in zip(a.comps, b.comps)], a.width, sname=a.sname)
    c = join_i(agg(a), agg(b))
    n = max(len(a.comps), len(b.comps))
    return V(kind, a.shape if len(a.comps) >= len(b.comps) else b.shape, [c] * n, max(a.width, b.width),
             sname=a.sname or b.sname)


def widen(old, new):
    if old is None or new is None or old.shape != new.shape or len(old.comps) != len(new.comps) \
            or new.shape == "cond":
        return new
    if new.shape == "array":
        return V(new.kind, "array", [], new.width, elem=widen(old.elem, new.elem))
    comps = []
    for o, n in zip(old.comps, new.comps):
        lo, hi = n.lo, n.hi
        if lo < o.lo:
            lo = INT_RANGE[new.kind][0] if new.kind in INT_RANGE else -INF
        if hi > o.hi:
            hi = INT_RANGE[new.kind][1] if new.kind in INT_RANGE else INF
        comps.append(I(lo, hi, n.nan, n.why))
    return V(new.kind, new.shape, comps, new.width, sname=new.sname)


def coerce(v, kind):
    """v converted to base kind `kind` (component-wise)."""
    if v.shape == "array":
        return V(kind, "array", [], v.width, elem=coerce(v.elem, kind))
    if kind == v.kind or kind in ("s", "o", "v") or v.kind in ("s", "o", "v"):
        return v
    comps = []
    for c in v.comps:
        if kind in FLOATS:
            if c.nan and v.kind in FLOATS:
                comps.append(I(-INF, INF, True, c.why))
                continue
            lo, hi = finish(ex(c.lo), ex(c.hi), kind)
            comps.append(I(lo, hi, c.nan, c.why, nz=c.nz if v.kind in FLOATS else False))
        elif kind in INT_RANGE:
            rlo, rhi = INT_RANGE[kind]
            if v.kind in FLOATS or c.nan:
                if not c.nan and rlo <= c.lo and c.hi <= rhi:
                    comps.append(I(float(math.trunc(c.lo)), float(math.trunc(c.hi))))
                else:
                    comps.append(I(rlo, rhi))
            else:
                comps.append(I(max(c.lo, rlo), min(c.hi, rhi)) if rlo <= c.lo and c.hi <= rhi else I(rlo, rhi))
        else:
            comps.append(c)
    return V(kind, v.shape, comps, v.width, sname=v.sname)


def to_float_kind(v):
    return v if v.kind in FLOATS else coerce(v, "f")


def result_kind(a, b):
    """The precision of an operation: float16 only when no operand is float."""
    ks = {a.kind, b.kind}
    if "f" in ks:
        return "f"
    if "h" in ks:
        return "h"
    if "u" in ks:
        return "u"
    return "i" if "i" in ks else a.kind


# ---------------------------------------------------------------------------------------------
# Interval arithmetic with NaN rules.
def has_zero(c):
    return c.lo <= 0 <= c.hi


def has_inf(c):
    return math.isinf(c.lo) or math.isinf(c.hi)


def i_add(a, b, kind, where):
    if a.nan or b.nan:
        return I(-INF, INF, True, a.why if a.nan else b.why)
    if (a.hi == INF and b.lo == -INF) or (a.lo == -INF and b.hi == INF):
        return top(f"inf - inf possible in `{where[0]}` ({where[1]})")
    lo_e = a.lo + b.lo if (math.isinf(a.lo) or math.isinf(b.lo)) else ex(a.lo) + ex(b.lo)
    hi_e = a.hi + b.hi if (math.isinf(a.hi) or math.isinf(b.hi)) else ex(a.hi) + ex(b.hi)
    lo, hi = finish(lo_e, hi_e, kind)
    return I(lo, hi, nz=a.nz and b.nz)


def i_neg(a):
    return I(-a.hi, -a.lo, a.nan, a.why, nz=a.lo <= 0 <= a.hi)


def i_mul(a, b, kind, where):
    if a.nan or b.nan:
        return I(-INF, INF, True, a.why if a.nan else b.why)
    if (has_zero(a) and has_inf(b)) or (has_zero(b) and has_inf(a)):
        return top(f"0 * inf possible in `{where[0]}` ({where[1]})")
    ps = []
    for x in (a.lo, a.hi):
        for y in (b.lo, b.hi):
            if math.isinf(x) or math.isinf(y):
                ps.append(x * y)
            else:
                ps.append(ex(x) * ex(y))
    lo, hi = finish(min(ps), max(ps), kind)
    # a product is -0 only where a 0 meets a negative (or a -0 a positive)
    nz = (has_zero(a) and (b.lo < 0 or a.nz)) or (has_zero(b) and (a.lo < 0 or b.nz))
    return I(lo, hi, nz=nz)


def i_sq(a, kind):
    if a.nan:
        return I(-INF, INF, True, a.why)
    m = max(abs(a.lo), abs(a.hi))
    z = 0.0 if has_zero(a) else min(abs(a.lo), abs(a.hi))
    lo, hi = finish(ex(z) * ex(z) if not math.isinf(z) else INF, ex(m) * ex(m) if not math.isinf(m) else INF, kind)
    return I(lo, hi, nz=False)


def i_div(a, b, kind, where):
    if a.nan or b.nan:
        return I(-INF, INF, True, a.why if a.nan else b.why)
    k = kind if kind in LIMITS else "f"
    tiny, big = LIMITS[k][1], LIMITS[k][4]
    small = b.lo < tiny and b.hi > -tiny
    if small and has_zero(a):
        return top(f"0 / 0 possible in `{where[0]}` ({where[1]})")
    if has_inf(a) and (has_inf(b) or b.hi > big or b.lo < -big):
        return top(f"inf / inf possible in `{where[0]}` ({where[1]})")
    if small:
        if b.lo >= 0 and not b.nz and a.lo > 0:  # a positive over +0 or more: up to +inf
            return I(*finish(ex(a.lo) / ex(b.hi) if not has_inf(b) else 0.0, INF, kind, ulps=3), nz=False)
        if b.lo >= 0 and not b.nz and a.hi < 0:
            return I(*finish(-INF, ex(a.hi) / ex(b.hi) if not has_inf(b) else 0.0, kind, ulps=3))
        return I(-INF, INF)
    ps = []
    for x in (a.lo, a.hi):
        for y in (b.lo, b.hi):
            if math.isinf(x):
                ps.append(x * (1 if y > 0 else -1))
            elif math.isinf(y):
                ps.append(0.0)
            else:
                ps.append(ex(x) / ex(y))
    lo, hi = finish(min(ps), max(ps), kind, ulps=3)
    nz = (has_zero(a) and (b.lo < 0 or a.nz)) or (a.lo < 0 and b.hi > 0) or (a.hi > 0 and b.lo < 0) or b.nz
    return I(lo, hi, nz=nz)


def i_minmax(a, b, fn):
    return I(fn(a.lo, b.lo), fn(a.hi, b.hi), nz=a.nz or b.nz)


def i_float_fn(a, kind, lo, hi, rel=1e-5, absl=0.0):
    """Bounds computed in double, with a relative and absolute margin, rounded outward."""
    def out(x, up):
        if math.isinf(x) or math.isnan(x):
            return x
        m = abs(x) * rel + absl
        return x + m if up else x - m
    return I(*finish(out(lo, False), out(hi, True), kind))


def safe_exp2(x):
    try:
        return 2.0 ** x
    except OverflowError:
        return INF


def safe_log2(x):
    if x == 0:
        return -INF
    if math.isinf(x):
        return INF
    return math.log2(x)


# ---------------------------------------------------------------------------------------------
# The analysis.
class Finding:
    def __init__(self, file, line, call, issues):
        self.file, self.line, self.call, self.issues = file, line, call, issues


class Analyzer:
    def __init__(self, prog):
        self.p = prog
        self.findings = {}        # (file, line, call) -> Finding
        self.checked = {}         # (file, line, call) -> proven?
        self.callsites = {}       # id(func) -> [args]
        self.memo = {}
        self.reporting = True
        self.unresolved = set()
        self.global_cache = {}
        self.funcs = []
        self.cur_file = None
        self.cur_func = None
        self.loop_stack = []
        self.scopes = []
        self.returns = None
        self.rtype = None
        self.depth = 0
        self.outs = {}
        for info in prog.files.values():
            for f in info.functions:
                self.funcs.append(f)
        self.includers = {}
        for rel in prog.files:
            for other in self.visible_files(rel)[1:]:
                self.includers.setdefault(other, []).append(rel)
        self.asserts = {}         # (file, line) -> (lo, hi) or None: a nan-safe annotation on a definition
        self.left_undefined = set()  # (file, line) of nan-unguarded annotations: their results may be NaN
        self.used_asserts = set()

    # -- resolution
    def visible_files(self, rel):
        seen, order, stack = set(), [], [rel]
        while stack:
            r = stack.pop(0)
            if r in seen or r not in self.p.files:
                continue
            seen.add(r)
            order.append(r)
            for inc in self.p.files[r].includes:
                stack.append(inc)
        return order

    def contexts(self, file):
        """Where a name used in `file` may be defined: the file and its includes; failing that, what
        each file that includes it sees (a name its includer provides)."""
        yield self.visible_files(file)
        for inc in self.includers.get(file, []):
            yield self.visible_files(inc)

    def resolve_funcs(self, name, nargs, file, caller=None):
        """The definitions a call may reach: within one reading of an instantiated file, only that
        reading's."""
        caller = caller if caller is not None else self.cur_func
        out = self.resolve_all(name, nargs, file)
        if caller is not None and caller.instance is not None:
            same = [f for f in out if f.file != caller.file or f.instance == caller.instance]
            return same or out
        return out

    def resolve_all(self, name, nargs, file):
        out = []
        for k, vis in enumerate(self.contexts(file)):
            for rel in vis:
                c = [f for f in self.p.files[rel].functions if f.name == name and len(f.params) == nargs]
                if c:
                    out.extend(f for f in c if f not in out)
                    break
            if out and k == 0:
                break
        return out

    def lookup_global(self, name, file):
        """A global of the file or its includes; else (a name its includer provides) the join of
        every definition in the shaders."""
        found = []
        for k, vis in enumerate(self.contexts(file)):
            here = [r for r in vis if name in self.p.files[r].globals][:1]
            found.extend(r for r in here if r not in found)
            if found and k == 0:
                break
        out = None
        for rel in found:
            out = join(out, self.global_value(rel, name))
        return out

    def global_value(self, rel, name):
        key = (rel, name)
        if key in self.global_cache:
            return self.global_cache[key]
        ty, arr, init, const, origin = self.p.files[rel].globals[name]
        self.global_cache[key] = default_value(self.p, ty, f"`{name}` while it is being defined")
        if const and init is not None and not self.is_spec(rel, name):
            saved = (self.cur_file, self.reporting)
            self.cur_file, self.reporting = rel, False
            try:
                v = self.ev(init, {})
            finally:
                self.cur_file, self.reporting = saved
            info = type_info(self.p, ty)
            if info and not arr:
                v = coerce(v, info[0])
        elif const and init is not None:  # a specialization constant: any value of its type
            v = default_value(self.p, ty, f"specialization constant `{name}` ({rel})", arr)
        else:
            what = {"uniform": "uniform", "buffer": "storage buffer", "input": "shader input",
                    "block": "push constant", "output": "output", "global": "global"}[origin]
            v = default_value(self.p, ty, f"{what} `{name}` ({rel})", arr)
        self.global_cache[key] = v
        return v

    def is_spec(self, rel, name):
        return name in self.p.files[rel].spec

    # -- reporting
    def where(self, node):
        return (node.text, f"{self.cur_file}:{node.line}")

    def record(self, node, issues, name):
        key = (self.cur_file, node.line, node.text)
        if not self.reporting:
            return
        if issues:
            f = self.findings.get(key)
            if f is None:
                self.findings[key] = Finding(self.cur_file, node.line, node.text, dict(issues))
            else:
                for k, v in issues.items():
                    f.issues.setdefault(k, v)
            self.checked[key] = False
        else:
            self.checked.setdefault(key, True)

    # -- environments
    @staticmethod
    def path(node):
        if node.k == "name":
            return node.a
        if node.k == "member":
            p = Analyzer.path(node.a[0])
            return None if p is None else p + "." + node.a[1]
        if node.k == "index" and node.a[1].k == "num":
            p = Analyzer.path(node.a[0])
            return None if p is None else p + "[" + node.a[1].a + "]"
        return None

    @staticmethod
    def root(path):
        return re.match(r"\??([A-Za-z_]\w*)", path).group(1)

    def kill(self, env, root, conds=True):
        """Forget the facts on `root` (it changes), and the condition variables that mention it."""
        for k in [k for k in env if k != root and (self.root(k) == root if k[0] != "?"
                                                     else conds and (root in env[k].sname or k == "?" + root))]:
            del env[k]

    def join_env(self, a, b):
        if a is None:
            return b
        if b is None:
            return a
        return {k: (join(a[k], b[k]) if k[0] != "?" else a[k]) for k in a
                if k in b and (k[0] != "?" or a[k].elem is b[k].elem)}

    # -- expressions
    def ev(self, n, env):
        m = getattr(self, "ev_" + n.k.replace("?:", "ternary"))
        return m(n, env)

    def ev_num(self, n, env):
        s = n.a
        if re.match(r"0[xX]", s):
            v = float(int(s.rstrip("uU"), 16))
            return scalar("u" if s[-1] in "uU" else "i", v, v)
        if s[-1] in "uU":
            v = float(int(s[:-1]))
            return scalar("u", v, v)
        if re.search(r"[.eE]|[fF]$", s) and not re.match(r"^\d+$", s):
            kind = "h" if s.lower().endswith("hf") else "f"
            body = re.sub(r"(hf|HF|lf|LF|f|F)$", "", s)
            x = Q(body)
            lo, hi = finish(x, x, kind)
            if lo != hi:  # nearest, as a compiler rounds a literal
                near = grid_nearest(float(x), kind) if abs(x) <= LIMITS[kind][0] else INF
                lo = hi = near
            return scalar(kind, lo, hi, nz=False)
        v = float(int(s))
        return scalar("i", v, v)

    def ev_bool(self, n, env):
        v = 1.0 if n.a else 0.0
        return scalar("b", v, v)

    def ev_name(self, n, env):
        if n.a in env:
            return env[n.a]
        g = self.lookup_global(n.a, self.cur_file)
        if g is not None:
            return g
        if n.a in GL_BUILTINS:
            return default_value(self.p, GL_BUILTINS[n.a], "")
        if n.a == "gl_FragCoord":
            return V("f", "vec", [I(-F32, F32) for _ in range(4)], 4)
        self.unresolved.add(f"{self.cur_file}:{n.line}: {n.a}")
        return V("f", "scalar", [top(f"unknown name `{n.a}` ({self.cur_file}:{n.line})")])

    def with_facts(self, base_node, v, env):
        """v (the value of base_node) with the components that facts on swizzles of it name."""
        p = self.path(base_node)
        if p is None or v.shape not in ("vec", "scalar"):
            return v
        comps = list(v.comps)
        changed = False
        for k, fv in env.items():
            if k.startswith(p + ".") and re.fullmatch(r"[xyzwrgbastpq]+", k[len(p) + 1:]):
                for j, ch in enumerate(k[len(p) + 1:]):
                    idx = SWIZ[ch]
                    if idx < len(comps) and j < len(fv.comps):
                        comps[idx] = fv.comps[j]
                        changed = True
        return V(v.kind, v.shape, comps, v.width) if changed else v

    def ev_member(self, n, env):
        p = self.path(n)
        if p is not None and p in env:
            return env[p]
        base, m = n.a
        b = self.ev(base, env)
        if b.shape in ("vec", "scalar") and b.kind not in ("s", "o") and re.fullmatch(r"[xyzwrgbastpq]+", m):
            b = self.with_facts(base, b, env)
            comps = []
            for ch in m:
                idx = SWIZ[ch]
                comps.append(b.comps[idx] if idx < len(b.comps) else b.comps[-1])
            return V(b.kind, "vec" if len(comps) > 1 else "scalar", comps, len(comps))
        if b.shape == "struct":
            for (name, ty, arr) in self.p.structs.get(b.sname, []):
                if name == m:
                    src = b.comps[0].why or "a value"
                    return default_value(self.p, ty, f"member `{n.text}` of {src}", arr)
        return V("f", "scalar", [top(f"`{n.text}` ({self.cur_file}:{n.line})")])

    def ev_index(self, n, env):
        p = self.path(n)
        if p is not None and p in env:
            return env[p]
        base, idx = n.a
        b = self.ev(base, env)
        iv = self.ev(idx, env)
        if b.shape == "array":
            return b.elem
        if b.shape == "vec":
            b = self.with_facts(base, b, env)
            if idx.k == "num":
                j = int(iv.comps[0].lo)
                if j < len(b.comps):
                    return V(b.kind, "scalar", [b.comps[j]])
            return V(b.kind, "scalar", [agg(b)])
        if b.shape == "mat":
            return V(b.kind, "vec", [b.comps[0]] * b.width, b.width)
        return V(b.kind, "scalar", [agg(b)])

    def ev_length(self, n, env):
        return scalar("i", 0.0, 2147483647.0)

    def ev_alt(self, n, env):
        name, alts = n.a
        out = None
        for a in alts:
            out = join(out, self.ev(a, dict(env)))
        return out if out is not None else V("f", "scalar", [top(f"empty macro {name}")])

    def ev_ternary(self, n, env):
        c, a, b = n.a
        cv = self.ev(c, env)
        lo, hi = cv.comps[0].lo, cv.comps[0].hi
        va = vb = None
        if hi > 0:
            ea = self.refine(c, True, dict(env))
            va = self.ev(a, ea)
        if lo < 1:
            eb = self.refine(c, False, dict(env))
            vb = self.ev(b, eb)
        return join(va, vb)

    def ev_un(self, n, env):
        op, e = n.a
        if op in ("++", "--"):
            v = self.step(self.ev(e, env), op, n)
            self.assign_to(e, v, env)
            return v
        v = self.ev(e, env)
        if op == "!":
            c = v.comps[0]
            return scalar("b", 1.0 - c.hi, 1.0 - c.lo) if v.kind == "b" else boolv()
        if op == "~":
            return default_value(self.p, "uint" if v.kind == "u" else "int", "")
        if op == "+":
            return v
        if v.kind in FLOATS:
            return V(v.kind, v.shape, [i_neg(c) for c in v.comps], v.width)
        if v.kind in INT_RANGE and v.shape == "scalar" and v.comps[0].lo == v.comps[0].hi and v.kind == "i":
            return scalar("i", -v.comps[0].hi, -v.comps[0].lo)
        return default_value(self.p, {"i": "int", "u": "uint"}.get(v.kind, "int"), "") if v.shape == "scalar" \
            else V(v.kind, v.shape, [I(*INT_RANGE.get(v.kind, (0.0, 1.0))) for _ in v.comps], v.width)

    def ev_post(self, n, env):
        op, e = n.a
        v = self.ev(e, env)
        self.assign_to(e, self.step(v, op, n), env)
        return v

    def step(self, v, op, n):
        """v + 1 or v - 1, of its own kind."""
        one = scalar(v.kind if v.kind in ("i", "u") else "f", 1.0, 1.0, nz=False)
        return self.arith("+" if op == "++" else "-", v, one, n)

    def ev_assign(self, n, env):
        op, lhs, rhs = n.a
        r = self.ev(rhs, env)
        if op != "=":
            l = self.ev(lhs, env)
            r = self.arith(op[:-1], l, r, n)
        r = self.asserted(r, n.line)
        self.assign_to(lhs, r, env)
        return r

    def asserted(self, v, line):
        """A value a `nan-safe` annotation on its definition's line vouches for: not NaN (in the
        annotation's range, where it gives one)."""
        key = (self.cur_file, line)
        if key not in self.asserts or v.kind not in FLOATS or v.shape == "array":
            return v
        rng = self.asserts[key]
        comps = []
        for c in v.comps:
            lo, hi = (c.lo, c.hi) if rng is None else rng
            if c.nan or (rng is not None and (lo > c.lo or hi < c.hi)):
                self.used_asserts.add(key)
            if rng is not None and not c.nan:
                lo, hi = max(lo, c.lo), min(hi, c.hi)
                if lo > hi:
                    lo, hi = rng
            comps.append(I(lo, hi))
        return V(v.kind, v.shape, comps, v.width, sname=v.sname)

    def assign_to(self, lhs, v, env):
        if lhs.k == "name":
            name = lhs.a
            if name not in env:
                self.kill(env, name)
                return  # a global: an output, a buffer
            old = env[name]
            if old.kind in FLOATS and v.kind != old.kind and old.shape != "array":
                v = coerce(v, old.kind)
            if old.shape == "vec" and v.shape == "scalar":
                v = V(v.kind, "vec", v.comps * old.width, old.width)
            self.kill(env, name)
            env[name] = v
            return
        p = self.path(lhs)
        root = self.root(lhs.text) if re.match(r"[A-Za-z_]", lhs.text) else None
        if root is None or root not in env:
            if root is not None:
                self.kill(env, root)
            return
        if lhs.k == "member" and lhs.a[0].k == "name" and re.fullmatch(r"[xyzwrgbastpq]+", lhs.a[1]) \
                and env[lhs.a[0].a].shape in ("vec", "scalar"):
            old = self.with_facts(lhs.a[0], env[lhs.a[0].a], env)
            comps = list(old.comps)
            for j, ch in enumerate(lhs.a[1]):
                src = v.comps[j] if j < len(v.comps) else v.comps[-1]
                if SWIZ[ch] < len(comps):
                    comps[SWIZ[ch]] = src
            self.kill(env, root)
            env[root] = V(old.kind, old.shape, comps, old.width)
            return
        if lhs.k == "index" and lhs.a[0].k == "name" and env[lhs.a[0].a].shape in ("vec", "array"):
            old = env[lhs.a[0].a]
            if old.shape == "array":
                new = V(old.kind, "array", [], old.width, elem=join(old.elem, v))
            else:
                iv = self.ev(lhs.a[1], env)
                comps = list(old.comps)
                if lhs.a[1].k == "num" and int(iv.comps[0].lo) < len(comps):
                    comps[int(iv.comps[0].lo)] = v.comps[0]
                else:
                    comps = [join_i(c, v.comps[0]) for c in comps]
                new = V(old.kind, old.shape, comps, old.width)
            self.kill(env, root)
            env[root] = new
            return
        # a member of a struct, or anything deeper: the fact on that path, the root no longer known
        old = env[root]
        self.kill(env, root)
        if old.shape == "struct":
            env[root] = old
            if p is not None:
                env[p] = v
        else:
            env[root] = join(old, V(old.kind, old.shape, [join_i(agg(v), agg(v))] * len(old.comps), old.width)) \
                if old.shape != "array" else V(old.kind, "array", [], old.width, elem=join(old.elem, v))

    def ev_bin(self, n, env):
        op, a, b = n.a
        if op in ("&&", "||"):
            va = self.ev(a, env)
            eb = self.refine(a, op == "&&", dict(env))
            vb = self.ev(b, eb)
            ca, cb = va.comps[0], vb.comps[0]
            if op == "&&":
                return scalar("b", min(ca.lo, cb.lo), min(ca.hi, cb.hi))
            return scalar("b", max(ca.lo, cb.lo), max(ca.hi, cb.hi))
        va = self.ev(a, env)
        vb = self.ev(b, env)
        if op in ("==", "!=", "<", ">", "<=", ">=", "^^"):
            return boolv()
        if op in ("%", "&", "|", "^", "<<", ">>"):
            k = result_kind(va, vb)
            w = max(len(va.comps), len(vb.comps))
            rng = INT_RANGE.get(k, INT_RANGE["i"])
            return V(k, "vec" if w > 1 else "scalar", [I(*rng) for _ in range(w)], w)
        if op in ("*",) and a.text == b.text and a.text and self.pure(a):
            return V(va.kind, va.shape, [i_sq(c, va.kind) for c in va.comps], va.width) if va.kind in FLOATS \
                else self.arith(op, va, vb, n)
        return self.arith(op, va, vb, n)

    def pure(self, node):
        if node.k in ("assign", "post") or (node.k == "un" and node.a[0] in ("++", "--")):
            return False
        if node.k == "call" and node.a[0] not in ("dot", "abs", "length"):
            return False
        for x in (node.a if isinstance(node.a, tuple) else ()):
            if isinstance(x, Node) and not self.pure(x):
                return False
            if isinstance(x, list) and not all(self.pure(y) for y in x if isinstance(y, Node)):
                return False
        return True

    def arith(self, op, va, vb, n):
        """+ - * / on scalars, vectors and matrices (with broadcasting)."""
        k = result_kind(va, vb)
        if k not in FLOATS:
            if va.shape == "scalar" and vb.shape == "scalar" and k == "i":
                a, b = va.comps[0], vb.comps[0]
                if a.lo == a.hi and b.lo == b.hi and op in "+-*":
                    r = {"+": a.lo + b.lo, "-": a.lo - b.lo, "*": a.lo * b.lo}[op]
                    if INT_RANGE["i"][0] <= r <= INT_RANGE["i"][1]:
                        return scalar("i", r, r)
            w = max(len(va.comps), len(vb.comps))
            return V(k, "vec" if w > 1 else "scalar", [I(*INT_RANGE.get(k, INT_RANGE["i"])) for _ in range(w)], w)
        va, vb = coerce(va, k) if va.kind not in FLOATS else va, coerce(vb, k) if vb.kind not in FLOATS else vb
        where = self.where(n)
        if op == "*" and (va.shape == "mat" or vb.shape == "mat"):
            return self.matmul(va, vb, k, where)
        f = {"+": lambda x, y: i_add(x, y, k, where), "-": lambda x, y: i_add(x, i_neg(y), k, where),
             "*": lambda x, y: i_mul(x, y, k, where), "/": lambda x, y: i_div(x, y, k, where)}[op]
        if va.shape == "mat" or vb.shape == "mat":
            return V(k, "mat", [f(agg(va), agg(vb))], max(va.width, vb.width))
        ca, cb = va.comps, vb.comps
        if len(ca) == 1 and len(cb) > 1:
            ca = ca * len(cb)
        if len(cb) == 1 and len(ca) > 1:
            cb = cb * len(ca)
        if len(ca) != len(cb):
            ca, cb = [agg(va)] * max(len(ca), len(cb)), [agg(vb)] * max(len(ca), len(cb))
        comps = [f(x, y) for x, y in zip(ca, cb)]
        return V(k, "vec" if len(comps) > 1 else "scalar", comps, len(comps))

    def matmul(self, va, vb, k, where):
        if va.shape == "mat" and vb.shape == "mat":
            m = agg(va)
            acc = i_mul(m, agg(vb), k, where)
            s = acc
            for _ in range(va.width - 1):
                s = i_add(s, acc, k, where)
            return V(k, "mat", [s], va.width)
        if va.shape == "mat" and vb.shape == "vec" or vb.shape == "mat" and va.shape == "vec":
            m, v = (agg(va), vb) if va.shape == "mat" else (agg(vb), va)
            s = None
            for c in v.comps:
                t = i_mul(m, c, k, where)
                s = t if s is None else i_add(s, t, k, where)
            width = va.width if va.shape == "mat" else vb.width
            return V(k, "vec", [s] * width, width)
        m = agg(va) if va.shape == "mat" else agg(vb)
        o = agg(vb) if va.shape == "mat" else agg(va)
        return V(k, "mat", [i_mul(m, o, k, where)], max(va.width, vb.width))

    def ev_ctor(self, n, env):
        ty, args = n.a
        vals = [self.ev(a, env) for a in args]
        info = type_info(self.p, ty)
        if info is None or info[0] == "s":
            return V("s", "struct", [I(0.0, 0.0, True, f"a constructed {ty}")], sname=ty)
        kind, shape, width = info
        vals = [coerce(v, kind) for v in vals]
        if shape == "mat":
            c = None
            for v in vals:
                c = agg(v) if c is None else join_i(c, agg(v))
            if len(vals) == 1 and vals[0].shape == "scalar":
                c = join_i(c, I(0.0, 0.0))
            return V(kind, "mat", [c], width)
        comps = []
        for v in vals:
            comps.extend(v.comps if v.shape != "mat" else [v.comps[0]] * (v.width * v.width))
        if shape == "scalar":
            return V(kind, "scalar", comps[:1])
        if len(comps) == 1:
            comps = comps * width
        comps = comps[:width]
        while len(comps) < width:
            comps.append(comps[-1])
        return V(kind, "vec", comps, width)

    def ev_arrayctor(self, n, env):
        ty, args = n.a
        info = type_info(self.p, ty) or ("f", "scalar", 1)
        e = None
        for a in args:
            e = join(e, coerce(self.ev(a, env), info[0]))
        return V(info[0], "array", [], info[2], elem=e)

    # -- calls
    def ev_call(self, n, env):
        name, args = n.a
        if name in TARGETS:
            return self.target(n, env)
        if name in FINITE_TESTS or name in ("isnan", "isinf", "any", "all", "not"):
            for a in args:
                self.ev(a, env)
            return boolv()
        if name in ("equal", "notEqual", "lessThan", "greaterThan", "lessThanEqual", "greaterThanEqual"):
            vals = [self.ev(a, env) for a in args]
            return V("b", vals[0].shape, [I(0.0, 1.0) for _ in vals[0].comps], vals[0].width)
        if name == "finiteOr":
            x, d = self.ev(args[0], env), self.ev(args[1], env)
            self.note_call(name, args, [x, d], n)
            comps = []
            for c in x.comps:
                lo = max(c.lo, -LIMITS["f"][0]) if not c.nan else -LIMITS["f"][0]
                hi = min(c.hi, LIMITS["f"][0]) if not c.nan else LIMITS["f"][0]
                r = I(lo, hi)
                if c.nan or has_inf(c):
                    r = join_i(r, agg(d)) if c.nan else r
                comps.append(r)
            return V("f", x.shape, comps, x.width)
        b = getattr(self, "b_" + name, None)
        if b is not None:
            return b(n, [self.ev(a, env) for a in args], env, args)
        funcs = self.resolve_funcs(name, len(args), self.cur_file)
        if not funcs:
            vals = [self.ev(a, env) for a in args]
            self.unresolved.add(f"{self.cur_file}:{n.line}: {name}()")
            return V("f", "scalar", [top(f"unknown function `{name}` ({self.cur_file}:{n.line})")])
        vals = [self.ev(a, env) for a in args]
        return self.call_user(funcs, vals, args, n, env)

    def note_call(self, name, args, vals, n):
        for f in self.matching(self.resolve_funcs(name, len(args), self.cur_file), vals):
            if self.reporting:
                self.callsites.setdefault(id(f), []).append((self.bind(f, vals), {}))

    def matching(self, funcs, vals):
        """Overload resolution: the candidates whose parameters match the arguments' widths, and of
        those the ones whose float precisions match exactly, if any."""
        if len(funcs) == 1:
            return funcs
        m, exact = [], []
        for f in funcs:
            ok, same = True, True
            for (mode, ty, _, arr), v in zip(f.params, vals):
                info = type_info(self.p, ty)
                if info and v.shape in ("vec", "scalar") and info[1] in ("vec", "scalar") \
                        and (info[2] if info[1] == "vec" else 1) != len(v.comps):
                    ok = False
                if info and info[0] in FLOATS and v.kind in FLOATS and info[0] != v.kind:
                    same = False
            if ok:
                m.append(f)
                if same:
                    exact.append(f)
        return exact or m or funcs

    def global_facts(self, env):
        """What the caller knows of read-only globals (push.samples >= 1 inside a loop over it):
        true in the callee too, which cannot change them."""
        return {k: v for k, v in env.items() if self.root(k) not in env}

    def call_user(self, funcs, vals, args, n, env):
        funcs = self.matching(funcs, vals)
        out = None
        gf = self.global_facts(env)
        for f in funcs:
            pv = self.bind(f, vals)
            if self.reporting:
                self.callsites.setdefault(id(f), []).append((pv, gf))
            key = (id(f), tuple(v.key() for v in pv), tuple(sorted((k, v.key()) for k, v in gf.items())))
            if key not in self.memo:
                self.memo[key] = (V("f", "scalar", [top("a recursive call")]), {})
                self.memo[key] = self.run(f, pv, report=False, facts=gf)
            ret, outs = self.memo[key]
            out = join(out, ret)
            for (mode, ty, pname, arr), a in zip(f.params, args):
                if mode in ("out", "inout"):
                    v = outs.get(pname)
                    if v is None:
                        v = default_value(self.p, ty, f"out parameter `{pname}` of {f.name}", arr)
                    self.assign_to(a, v, env)
        return out

    def bind(self, f, vals):
        out = []
        for (mode, ty, pname, arr), v in zip(f.params, vals):
            info = type_info(self.p, ty)
            if mode == "out":
                out.append(default_value(self.p, ty, f"out parameter `{pname}` before it is written", arr))
                continue
            if info and not arr and info[0] in FLOATS + tuple(INT_RANGE):
                v = coerce(v, info[0])
                if info[1] == "vec" and v.shape == "scalar":
                    v = V(v.kind, "vec", v.comps * info[2], info[2])
            out.append(v)
        return out

    def target(self, n, env):
        name, args = n.a
        vals = [self.ev(a, env) for a in args]
        issues = {}
        for j, (a, v) in enumerate(zip(args, vals)):
            if v.kind in FLOATS and v.nan():
                issues[j + 1] = (a.text, v.why())
        self.record(n, issues, name)
        if any(v.kind in FLOATS for v in vals):
            k = "f" if any(v.kind == "f" for v in vals) else "h"
            fl = [coerce(v, k) if v.kind not in FLOATS else v for v in vals]
        else:
            k = "u" if any(v.kind == "u" for v in vals) else "i"
            fl = vals
        w = max(len(v.comps) for v in fl)

        fmax = LIMITS[k][0] if k in LIMITS else INF
        undefined = issues and (self.cur_file, n.line) in self.left_undefined
        why = next(iter(issues.values()))[1] if issues else None

        def comp(v, i):
            c = v.comps[i] if len(v.comps) == w else v.comps[0] if len(v.comps) == 1 else agg(v)
            if c.nan:  # reported once: taken as guarded (finite) from here on
                return I(max(c.lo, -fmax), min(c.hi, fmax))
            return I(c.lo, c.hi, nz=c.nz)
        if undefined:  # left undefined on purpose: what it returns for a NaN may be NaN
            return V(k, "vec" if w > 1 else "scalar", [top(f"{name} of a NaN left undefined on purpose "
                                                           f"({self.cur_file}:{n.line}): {why}")] * w, w)
        comps = []
        for i in range(w):
            cs = [comp(v, i) for v in fl]
            if name in ("step", "smoothstep"):
                comps.append(I(0.0, 1.0))
            elif name in ("min", "fmin", "min3"):
                r = cs[0]
                for c in cs[1:]:
                    r = i_minmax(r, c, min)
                comps.append(r)
            elif name in ("max", "fmax", "max3"):
                r = cs[0]
                for c in cs[1:]:
                    r = i_minmax(r, c, max)
                comps.append(r)
            else:  # clamp, mid3: min(max(x, lo), hi)
                r = i_minmax(i_minmax(cs[0], cs[1], max), cs[2], min)
                if r.lo > r.hi:
                    r = I(min(cs[1].lo, cs[2].lo), max(cs[1].hi, cs[2].hi))
                comps.append(r)
        return V(k, "vec" if w > 1 else "scalar", comps, w)

    # -- builtins: b_NAME(node, values, env, arg nodes)
    def unary_map(self, vals, fn):
        v = to_float_kind(vals[0])
        return V(v.kind, v.shape, [fn(c, v.kind) if not c.nan else I(-INF, INF, True, c.why) for c in v.comps],
                 v.width)

    def b_abs(self, n, vals, env, args):
        v = vals[0]
        if v.kind not in FLOATS:
            return v
        def f(c, k):
            if c.lo >= 0:
                return I(c.lo, c.hi, nz=False)
            if c.hi <= 0:
                return I(-c.hi, -c.lo, nz=False)
            return I(0.0, max(-c.lo, c.hi), nz=False)
        return self.unary_map(vals, f)

    def b_sign(self, n, vals, env, args):
        return self.unary_map(vals, lambda c, k: I(-1.0, 1.0))

    def b_floor(self, n, vals, env, args):
        return self.unary_map(vals, lambda c, k: I(math.floor(c.lo) if not math.isinf(c.lo) else c.lo,
                                                   math.floor(c.hi) if not math.isinf(c.hi) else c.hi))
    b_ceil = b_round = b_trunc = b_roundEven = lambda self, n, vals, env, args: self.unary_map(
        vals, lambda c, k: I(math.floor(c.lo) if not math.isinf(c.lo) else c.lo,
                             math.ceil(c.hi) if not math.isinf(c.hi) else c.hi))

    def b_fract(self, n, vals, env, args):
        w = self.where(n)
        return self.unary_map(vals, lambda c, k: I(0.0, 1.0) if not has_inf(c) else top(f"fract of inf in `{w[0]}` ({w[1]})"))

    def b_sqrt(self, n, vals, env, args):
        w = self.where(n)
        def f(c, k):
            if c.lo < 0:
                return top(f"sqrt of a value that may be negative in `{w[0]}` ({w[1]})")
            r = i_float_fn(c, k, math.sqrt(c.lo), math.sqrt(c.hi) if not math.isinf(c.hi) else INF, rel=1e-6)
            return I(r.lo, r.hi, nz=c.nz)  # sqrt(-0) is -0
        return self.unary_map(vals, f)

    def b_inversesqrt(self, n, vals, env, args):
        w = self.where(n)
        def f(c, k):
            if c.lo < 0:
                return top(f"inversesqrt of a value that may be negative in `{w[0]}` ({w[1]})")
            lo = 0.0 if math.isinf(c.hi) else 1.0 / math.sqrt(c.hi) if c.hi > 0 else INF
            hi = INF if c.lo < LIMITS[k][1] else 1.0 / math.sqrt(c.lo)
            if c.nz:  # inversesqrt(-0) is -inf
                lo = -INF
            return i_float_fn(c, k, lo, hi, rel=1e-6)
        return self.unary_map(vals, f)

    def log_i(self, c, k, w):
        if c.lo < 0:
            return top(f"log of a value that may be negative in `{w[0]}` ({w[1]})")
        lo = -INF if c.lo < LIMITS[k][1] else safe_log2(c.lo)
        return i_float_fn(c, k, lo, safe_log2(c.hi), rel=1e-6, absl=1e-6)

    def b_log2(self, n, vals, env, args):
        w = self.where(n)
        return self.unary_map(vals, lambda c, k: self.log_i(c, k, w))

    def b_log(self, n, vals, env, args):
        w = self.where(n)
        def f(c, k):
            r = self.log_i(c, k, w)
            return r if r.nan else I(*finish(r.lo * math.log(2) * (1 + 1e-6) if r.lo < 0 else r.lo * math.log(2) * (1 - 1e-6),
                                             r.hi * math.log(2) * (1 + 1e-6) if r.hi > 0 else r.hi * math.log(2) * (1 - 1e-6), k))
        return self.unary_map(vals, f)

    def exp2_i(self, c, k):
        return i_float_fn(c, k, safe_exp2(c.lo) if not math.isinf(c.lo) else (0.0 if c.lo < 0 else INF),
                          safe_exp2(c.hi) if not math.isinf(c.hi) else (0.0 if c.hi < 0 else INF), rel=1e-3)

    def b_exp2(self, n, vals, env, args):
        return self.unary_map(vals, lambda c, k: self.exp2_i(c, k))

    def b_exp(self, n, vals, env, args):
        l2e = 1.4426950408889634
        return self.unary_map(vals, lambda c, k: self.exp2_i(I(c.lo * l2e, c.hi * l2e), k))

    def b_pow(self, n, vals, env, args):
        # pow(x, y) = exp2(y * log2(x)), as its precision is defined: every NaN that form allows
        x, y = to_float_kind(vals[0]), to_float_kind(vals[1])
        w = self.where(n)
        k = result_kind(x, y)
        wd = max(len(x.comps), len(y.comps))
        comps = []
        for i in range(wd):
            cx = x.comps[i] if len(x.comps) == wd else x.comps[0]
            cy = y.comps[i] if len(y.comps) == wd else y.comps[0]
            if cx.nan or cy.nan:
                comps.append(I(-INF, INF, True, cx.why if cx.nan else cy.why))
                continue
            if cx.lo < 0:
                comps.append(top(f"pow of a base that may be negative in `{w[0]}` ({w[1]})"))
                continue
            lg = self.log_i(cx, k, w)
            t = i_mul(cy, lg, k, w)
            comps.append(t if t.nan else self.exp2_i(t, k))
        return V(k, "vec" if wd > 1 else "scalar", comps, wd)

    def b_sin(self, n, vals, env, args):
        w = self.where(n)
        return self.unary_map(vals, lambda c, k: top(f"sin/cos of inf in `{w[0]}` ({w[1]})") if has_inf(c)
                              else I(*finish(-1.0 - 2.0**-10, 1.0 + 2.0**-10, k)))
    b_cos = b_sin

    def b_acos(self, n, vals, env, args):
        w = self.where(n)
        return self.unary_map(vals, lambda c, k: I(*finish(-0.01, math.pi + 0.01, k)) if -1 <= c.lo and c.hi <= 1
                              else top(f"acos/asin outside [-1, 1] in `{w[0]}` ({w[1]})"))
    b_asin = b_acos

    def b_atan(self, n, vals, env, args):
        w = self.where(n)
        if len(vals) == 1:
            return self.unary_map(vals, lambda c, k: I(*finish(-math.pi / 2 - 0.01, math.pi / 2 + 0.01, k)))
        y, x = to_float_kind(vals[0]), to_float_kind(vals[1])
        k = result_kind(y, x)
        comps = []
        for cy, cx in zip(y.comps, x.comps):
            if cy.nan or cx.nan:
                comps.append(I(-INF, INF, True, cy.why if cy.nan else cx.why))
            elif (has_zero(cy) and has_zero(cx)) or (has_inf(cy) and has_inf(cx)):
                comps.append(top(f"atan(0, 0) possible in `{w[0]}` ({w[1]})"))
            else:
                comps.append(I(*finish(-math.pi - 0.01, math.pi + 0.01, k)))
        return V(k, "vec" if len(comps) > 1 else "scalar", comps, len(comps))

    def b_degrees(self, n, vals, env, args):
        return self.arith("*", vals[0], scalar("f", 57.29577, 57.29579), n)

    def b_radians(self, n, vals, env, args):
        return self.arith("*", vals[0], scalar("f", 0.0174532, 0.0174533), n)

    def dot_v(self, a, b, n, square=False):
        a, b = to_float_kind(a), to_float_kind(b)
        k = result_kind(a, b)
        w = self.where(n)
        s = None
        for ca, cb in zip(a.comps, b.comps):
            t = i_sq(ca, k) if square else i_mul(ca, cb, k, w)
            s = t if s is None else i_add(s, t, k, w)
        return V(k, "scalar", [s])

    def b_dot(self, n, vals, env, args):
        return self.dot_v(vals[0], vals[1], n, square=args[0].text == args[1].text and self.pure(args[0]))

    def b_length(self, n, vals, env, args):
        d = self.dot_v(vals[0], vals[0], n, square=True)
        return self.b_sqrt(n, [d], env, args)

    def b_distance(self, n, vals, env, args):
        return self.b_length(n, [self.arith("-", vals[0], vals[1], n)], env, args)

    def b_normalize(self, n, vals, env, args):
        v = to_float_kind(vals[0])
        w = self.where(n)
        if v.nan():
            return V(v.kind, v.shape, [I(-INF, INF, True, v.why())] * len(v.comps), v.width)
        lo_ok = any(c.lo > 1e-15 or c.hi < -1e-15 for c in v.comps)
        hi_ok = all(max(abs(c.lo), abs(c.hi)) < 1e15 for c in v.comps)
        if lo_ok and hi_ok:
            # each component over the shortest length the vector can have, at most 1
            shortest = math.sqrt(sum(0.0 if has_zero(c) else min(abs(c.lo), abs(c.hi)) ** 2 for c in v.comps))
            comps = []
            for c in v.comps:
                mag = min(1.0, max(abs(c.lo), abs(c.hi)) / shortest) * (1 + 1e-5) + 1e-7
                comps.append(I(*finish(0.0 if c.lo >= 0 else -mag, 0.0 if c.hi <= 0 else mag, v.kind)))
            return V(v.kind, v.shape, comps, v.width)
        why = f"normalize of a vector that may be 0 or overflow in `{w[0]}` ({w[1]})"
        return V(v.kind, v.shape, [top(why)] * len(v.comps), v.width)

    def b_cross(self, n, vals, env, args):
        a, b = to_float_kind(vals[0]), to_float_kind(vals[1])
        k = result_kind(a, b)
        w = self.where(n)
        ca, cb = a.comps, b.comps
        if len(ca) != 3 or len(cb) != 3:
            ca, cb = [agg(a)] * 3, [agg(b)] * 3
        comps = []
        for i, j in ((1, 2), (2, 0), (0, 1)):
            comps.append(i_add(i_mul(ca[i], cb[j], k, w), i_neg(i_mul(ca[j], cb[i], k, w)), k, w))
        return V(k, "vec", comps, 3)

    def b_reflect(self, n, vals, env, args):
        i_, nn = vals
        d = self.dot_v(nn, i_, n)
        t = self.arith("*", self.arith("*", scalar("f", 2.0, 2.0), d, n), nn, n)
        return self.arith("-", i_, t, n)

    def b_mix(self, n, vals, env, args):
        x, y, a = vals
        if a.kind == "b":
            return join(x, y)
        one = scalar("f", 1.0, 1.0)
        f1 = self.arith("+", self.arith("*", x, self.arith("-", one, a, n), n), self.arith("*", y, a, n), n)
        f2 = self.arith("+", x, self.arith("*", self.arith("-", y, x, n), a, n), n)
        return join(f1, f2)

    def b_frexp(self, n, vals, env, args):
        self.assign_to(args[1], default_value(self.p, "int", ""), env)
        w = self.where(n)
        return self.unary_map(vals[:1], lambda c, k: top(f"frexp of inf in `{w[0]}` ({w[1]})") if has_inf(c)
                              else I(-1.0, 1.0))

    def b_ldexp(self, n, vals, env, args):
        x, e = to_float_kind(vals[0]), vals[1]
        w = self.where(n)
        elo, ehi = agg(e).lo, agg(e).hi
        def f(c, k):
            m = max(abs(c.lo), abs(c.hi))
            if m == 0:
                return I(0.0, 0.0)
            if ehi > 1000 or m * 2.0 ** min(ehi, 1000) > LIMITS[k][0]:
                return top(f"ldexp may overflow (undefined) in `{w[0]}` ({w[1]})")
            s = 2.0 ** ehi
            return I(*finish(min(c.lo * s, c.lo * 2.0 ** elo), max(c.hi * s, c.hi * 2.0 ** elo), k))
        return self.unary_map([x], f)

    def b_floatBitsToUint(self, n, vals, env, args):
        return V("u", vals[0].shape, [I(*INT_RANGE["u"]) for _ in vals[0].comps], vals[0].width)
    b_floatBitsToInt = b_packFloat2x16 = b_bitfieldReverse = b_bitCount = b_findMSB = b_findLSB = b_floatBitsToUint
    b_packHalf2x16 = b_packUnorm4x8 = b_floatBitsToUint

    def b_uintBitsToFloat(self, n, vals, env, args):
        return V("f", vals[0].shape, [top(f"a float made from bits ({self.cur_file}:{n.line})") for _ in vals[0].comps],
                 vals[0].width)
    b_intBitsToFloat = b_uintBitsToFloat

    def b_texture(self, n, vals, env, args):
        return V("f", "vec", [top(f"texture or image read ({self.cur_file}:{n.line})") for _ in range(4)], 4)
    b_textureLod = b_texelFetch = b_imageLoad = b_textureGrad = b_texelFetchOffset = b_subpassLoad = b_texture

    def b_textureSize(self, n, vals, env, args):
        return V("i", "vec", [I(0.0, 2147483647.0), I(0.0, 2147483647.0)], 2)
    b_imageSize = b_textureSize

    def b_textureQueryLevels(self, n, vals, env, args):
        return scalar("i", 0.0, 2147483647.0)

    def b_imageStore(self, n, vals, env, args):
        return VOID

    # -- conditions
    def refine(self, c, truth, env):
        if c.k == "name" and "?" + c.a in env:
            return self.refine(env["?" + c.a].elem, truth, env)
        if c.k == "un" and c.a[0] == "!":
            return self.refine(c.a[1], not truth, env)
        if c.k == "bin" and c.a[0] in ("&&", "||"):
            op, a, b = c.a
            if (op == "&&") == truth:
                return self.refine(b, truth, self.refine(a, truth, env))
            e1 = self.refine(a, truth, dict(env))
            e2 = self.refine(b, truth, self.refine(a, not truth, dict(env)))
            return self.join_env(e1, e2)
        if c.k in ("call", "alt") and truth:
            name = c.a[0]
            args = c.a[1] if c.k == "call" else None
            if c.k == "alt" and name in FINITE_TESTS:
                args = None
            if name in FINITE_TESTS and args:
                self.make_finite(args[0], env)
            return env
        if c.k == "bin" and c.a[0] in ("<", "<=", ">", ">=", "=="):
            op, a, b = c.a
            flip = {"<": ">", "<=": ">=", ">": "<", ">=": "<=", "==": "=="}
            neg = {"<": ">=", "<=": ">", ">": "<=", ">=": "<"}
            if not truth:
                if op == "==":
                    return env
                op = neg[op]
            self.narrow(a, op, b, env)
            self.narrow(b, flip[op], a, env)
        return env

    def make_finite(self, a, env):
        p = self.path(a)
        if p is None:
            return
        v = self.ev(a, dict(env))
        if v.kind not in FLOATS:
            return
        fmax = LIMITS[v.kind][0]
        comps = [I(max(c.lo, -fmax), min(c.hi, fmax)) if not c.nan else I(-fmax, fmax) for c in v.comps]
        nv = V(v.kind, v.shape, comps, v.width)
        if a.k == "name" and a.a in env:
            self.kill(env, a.a, conds=False)
        env[p] = nv

    def narrow(self, a, op, b, env):
        p = self.path(a)
        if p is None:
            return
        try:
            va = self.ev(a, dict(env))
            vb = self.ev(b, dict(env))
        except RecursionError:
            return
        if va.shape != "scalar" or vb.shape != "scalar" or va.kind not in FLOATS + ("i", "u") or va.nan() \
                or vb.nan() or (va.kind in ("i", "u")) != (vb.kind in ("i", "u")):
            return
        x, y = va.comps[0], vb.comps[0]
        lo, hi = x.lo, x.hi
        step = 1.0 if va.kind in ("i", "u") else 0.0  # x < y for integers: x <= y - 1
        if op == "<":
            hi = min(hi, y.hi - step)
        elif op == "<=":
            hi = min(hi, y.hi)
        elif op == ">":
            lo = max(lo, y.lo + step)
        elif op == ">=":
            lo = max(lo, y.lo)
        elif op == "==":
            lo, hi = max(lo, y.lo), min(hi, y.hi)
        if lo > hi:
            return
        env[p] = V(va.kind, "scalar", [I(lo, hi)])

    # -- statements
    def run(self, f, params, report, facts=None):
        saved = (self.cur_file, self.reporting, self.returns, self.loop_stack, self.scopes, self.rtype, self.cur_func,
                 self.outs)
        self.cur_file, self.returns, self.loop_stack, self.scopes, self.rtype = f.file, [], [], [], f.rtype
        self.cur_func = f
        self.outs = {pname: None for (mode, ty, pname, arr) in f.params if mode in ("out", "inout") and pname}
        self.reporting = report and saved[1]
        self.depth += 1
        try:
            if self.depth > 60:
                return V("f", "scalar", [top("too deep")]), {}
            env = dict(facts or {})
            for (mode, ty, pname, arr), v in zip(f.params, params):
                if pname:
                    env[pname] = v
            end = self.stmt(f.body, env)
            self.note_outs(end)
            out = None
            for r in self.returns:
                out = join(out, r)
            if out is None:
                out = VOID if f.rtype == "void" else default_value(self.p, f.rtype, f"{f.name} returns nothing")
            return out, dict(self.outs)
        finally:
            self.depth -= 1
            (self.cur_file, self.reporting, self.returns, self.loop_stack, self.scopes, self.rtype,
             self.cur_func, self.outs) = saved

    def note_outs(self, env):
        if env is None:
            return
        for name in self.outs:
            if name in env:
                self.outs[name] = join(self.outs[name], env[name])

    def restore(self, env, scope):
        """Undoes in env what the declarations of one scope shadowed."""
        for name, old in scope.items():
            self.kill(env, name)
            env.pop(name, None)
            if old is not None:
                env.update(old)

    def unwind(self, env, depth):
        env = dict(env)
        for scope in reversed(self.scopes[depth:]):
            self.restore(env, scope)
        return env

    def scoped(self, s, env):
        if env is None:
            return None
        self.scopes.append({})
        out = self.stmt(s, env)
        scope = self.scopes.pop()
        if out is None:
            return None
        self.restore(out, scope)
        return out

    def stmt(self, s, env):
        if env is None:
            return None
        k = s.k
        if k == "block":
            self.scopes.append({})
            for x in s.a:
                env = self.stmt(x, env)
                if env is None:
                    break
            scope = self.scopes.pop()
            if env is not None:
                self.restore(env, scope)
            return env
        if k == "seq":
            for x in s.a:
                env = self.stmt(x, env)
                if env is None:
                    break
            return env
        if k == "decl":
            ty, decls, quals = s.a
            info = type_info(self.p, ty)
            for (name, arr, init) in decls:
                if init is not None:
                    v = self.ev(init, env)
                    if info and not arr and info[0] in FLOATS + tuple(INT_RANGE):
                        v = coerce(v, info[0])
                        if info[1] == "vec" and v.shape == "scalar":
                            v = V(v.kind, "vec", v.comps * info[2], info[2])
                else:
                    v = default_value(self.p, ty, f"`{name}` before it is assigned ({self.cur_file}:{s.line})", arr)
                v = self.asserted(v, s.line)
                if self.scopes and name not in self.scopes[-1]:
                    self.scopes[-1][name] = ({kk: vv for kk, vv in env.items() if self.root(kk) == name}
                                             if name in env else None)
                self.kill(env, name)
                env[name] = v
                if ty == "bool" and "const" in quals and init is not None and not arr:
                    # a condition variable: `if (shadeable)` later means what its test meant
                    env["?" + name] = V("b", "cond", [I(0.0, 1.0)], elem=init, sname=frozenset(
                        re.findall(r"[A-Za-z_]\w*", init.text)))
            return env
        if k == "expr":
            self.ev(s.a, env)
            return env
        if k == "if":
            c, th, el = s.a
            cv = self.ev(c, env)
            lo, hi = cv.comps[0].lo, cv.comps[0].hi
            t_out = self.scoped(th, self.refine(c, True, dict(env))) if hi > 0 else None
            f_env = self.refine(c, False, dict(env)) if lo < 1 else None
            f_out = self.scoped(el, f_env) if el is not None else f_env
            return self.join_env(t_out, f_out)
        if k == "ppif":
            out = None
            for arm in s.a:
                out = self.join_env(out, self.stmt(arm, dict(env)))
            return out
        if k == "return":
            if s.a is not None:
                v = self.asserted(self.ev(s.a, env), s.line)
                info = type_info(self.p, self.rtype)
                if info and info[0] in FLOATS + tuple(INT_RANGE):
                    v = coerce(v, info[0])
                self.returns.append(v)
            self.note_outs(env)
            return None
        if k == "discard":
            return None
        if k in ("break", "continue"):
            if self.loop_stack:
                ctx = self.loop_stack[-1]
                ctx[k].append(self.unwind(env, ctx["depth"]))
            return None
        if k == "for":
            return self.loop(s, env)
        if k == "do":
            body, c = s.a
            return self.loop(Node("for", (None, c, None, body), s.line), env, do=True)
        raise ParseError(f"statement {k}")

    def loop(self, s, env, do=False):
        init, cond, incr, body = s.a
        self.scopes.append({})
        if init is not None:
            env = self.stmt(init, env)
        head = env
        saved = self.reporting
        final = False
        it = 0
        exit_env = None
        while True:
            self.reporting = saved and final
            ctx = {"break": [], "continue": [], "depth": len(self.scopes)}
            self.loop_stack.append(ctx)
            h = dict(head)
            if cond is not None and not do:
                self.ev(cond, h)
                benv = self.refine(cond, True, dict(h))
            else:
                benv = dict(h)
            out = self.scoped(body, benv)
            self.loop_stack.pop()
            cont = out
            for e in ctx["continue"]:
                cont = self.join_env(cont, e)
            if cont is not None and incr is not None:
                cont = dict(cont)
                self.ev(incr, cont)
            if cont is not None and do and cond is not None:
                self.ev(cond, cont)
            new_head = self.join_env(head, cont)
            if final:
                exit_env = self.refine(cond, False, dict(h)) if cond is not None and not do else None
                if do and cond is not None and cont is not None:
                    exit_env = self.refine(cond, False, dict(cont))
                for e in ctx["break"]:
                    exit_env = self.join_env(exit_env, e)
                break
            if it >= 2:
                new_head = {k: widen(head[k], new_head[k]) for k in new_head if k in head}
            same = new_head.keys() == head.keys() and all(new_head[k].key() == head[k].key() for k in head)
            head = new_head
            it += 1
            if same or it > 12:
                final = True
        self.reporting = saved
        scope = self.scopes.pop()
        if exit_env is not None:
            self.restore(exit_env, scope)
        return exit_env

    # -- the whole program
    def callees(self, f):
        out = []

        def walk(x):
            if isinstance(x, Node):
                if x.k == "call":
                    out.extend(self.resolve_funcs(x.a[0], len(x.a[1]), f.file, caller=f))
                walk(x.a)
            elif isinstance(x, (list, tuple)):
                for y in x:
                    walk(y)
        walk(f.body)
        return out

    def analyse(self):
        order, seen, temp = [], set(), set()

        def visit(f):
            if id(f) in seen or id(f) in temp:  # GLSL has no recursion: a cycle is two overloads
                return
            temp.add(id(f))
            for g in self.callees(f):
                visit(g)
            temp.discard(id(f))
            seen.add(id(f))
            order.append(f)
        for f in self.funcs:
            visit(f)
        order.reverse()  # callers before callees
        done = {}
        for _ in range(6):  # until no function has new call sites (one pass unless overloads cross)
            for f in order:
                sites = self.callsites.get(id(f))
                if not sites:
                    sig = ", ".join(f"{ty} {pname}" for (mode, ty, pname, arr) in f.params)
                    sites = [(self.bind(f, [default_value(self.p, ty, f"parameter `{pname}` of {f.name}({sig}) "
                                                          f"({f.file}:{f.line}), which no shader calls", arr)
                                            for (mode, ty, pname, arr) in f.params]), {})]
                ran = done.setdefault(id(f), set())
                for params, facts in sites:  # each distinct call context on its own
                    key = self.context_key(params, facts)
                    if key in ran:
                        continue
                    ran.add(key)
                    self.reporting = True
                    self.run(f, params, report=True, facts=facts)
            if not any(self.context_key(p, g) not in done.get(id(f), set())
                       for f in order for p, g in self.callsites.get(id(f), [])):
                break

    @staticmethod
    def context_key(params, facts):
        return (tuple(v.key() for v in params), tuple(sorted((k, v.key()) for k, v in facts.items())))


F32 = LIMITS["f"][0]

# ---------------------------------------------------------------------------------------------
# Loading.
def shader_files(root):
    sd = os.path.join(root, "shaders")
    out = []
    for name in sorted(os.listdir(sd)):
        if name.endswith((".vert", ".frag", ".comp")):
            out.append("shaders/" + name)
    inc = os.path.join(sd, "include")
    if os.path.isdir(inc):
        for name in sorted(os.listdir(inc)):
            if name.endswith(".glsl"):
                out.append("shaders/include/" + name)
    return out


def aliases(macros):
    """Macros that stand for a type (the stricter precision where they have several definitions) and
    macros that stand for qualifiers."""
    alias, quals = {}, set()
    for name, defs in macros.items():
        bodies = [[t.s for t in d.body] for d in defs if d.params is None]
        if bodies and len(bodies) == len(defs) and all(len(b) == 1 and b[0] in TYPES for b in bodies):
            kinds = [b[0] for b in bodies]
            half = [k for k in kinds if TYPES[k][0] == "h"]
            alias[name] = half[0] if half else kinds[0]
        elif bodies and len(bodies) == len(defs) and all(b and all(x in QUALIFIERS for x in b) for b in bodies):
            quals.add(name)
    return alias, quals


def include_snapshots(events, start, used_by):
    """The macros in effect at each #include of a file: one state per combination of #if arms
    that define them differently (so that the definitions of one arm stay together), each state
    name -> definitions. A state whose definitions of the names the included file uses are all
    among another's is dropped (the other covers it); past MAX_STATES they are merged."""
    MAX_STATES = 8

    def merge(states):
        merged = {}
        for st in states:
            for name, defs in st.items():
                cur = merged.setdefault(name, [])
                cur.extend(d for d in defs if d not in cur)
        return merged

    def prune(states, names):
        def sig(st):
            return {n: {id(d) for d in st.get(n, [])} for n in names}
        sigs = [sig(st) for st in states]
        keep = []
        for i, st in enumerate(states):
            covered = any(j != i and all(sigs[i][n] <= sigs[j][n] for n in names) and
                          (sigs[i] != sigs[j] or j < i) for j in range(len(states)))
            if not covered:
                keep.append(st)
        return keep if len(keep) <= MAX_STATES else [merge(keep)]

    states, stack, out = [dict(start)], [], []
    for kind, arg in events:
        if kind == "define":
            states = [dict(st, **{arg.name: [arg]}) for st in states]
        elif kind == "undef":
            states = [{k: v for k, v in st.items() if k != arg} for st in states]
        elif kind == "if":
            stack.append([states, [], False])
        elif kind == "else" and stack:
            stack[-1][1].append(states)
            stack[-1][2] = True
            states = stack[-1][0]
        elif kind == "endif" and stack:
            pre, arms, had_else = stack.pop()
            arms.append(states)
            if not had_else:
                arms.append(pre)
            states = [st for arm in arms for st in arm]
            names = set().union(*(st.keys() for st in states))
            states = prune(states, names)
        elif kind == "include":
            names = used_by(arg)
            out.append((arg, prune(states, names) if names is not None else [merge(states)]))
    return out


def load(root):
    prog = Program()
    rels = shader_files(root)
    support = ["shaders/shared.h"] if os.path.exists(os.path.join(root, "shaders/shared.h")) else []
    pre = {}
    for rel in support + rels:
        text = open(os.path.join(root, rel), encoding="utf-8").read()
        pre[rel] = preprocess(rel, text, drop_cplusplus=rel.endswith(".h"))
        for m in pre[rel][1]:
            prog.macros.setdefault(m.name, []).append(m)
    prog.type_alias, prog.qual_macros = aliases(prog.macros)

    def resolve(rel, inc):
        for cand in (os.path.normpath(os.path.join(os.path.dirname(rel), inc)), os.path.normpath(os.path.join("shaders", inc))):
            if cand in pre:
                return cand
        return None
    # A file one includer includes more than once (brdf_functions.glsl, once per precision) is
    # read once per #include, with the macros in effect there.
    instances = {}

    def used_by(inc_rel):
        return {t.s for t in pre[inc_rel][0] if t.t == "id"} if inc_rel in pre else None
    for rel in support + rels:
        seen = {}
        for inc, snaps in include_snapshots(pre[rel][5], prog.macros, lambda inc: used_by(resolve(rel, inc))):
            target = resolve(rel, inc)
            if target:
                seen.setdefault(target, []).extend(snaps)
        for target, snaps in seen.items():
            if len(snaps) > 1:
                instances.setdefault(target, []).extend(snaps)
    for rel in support + rels:
        toks, macros, includes, comments, code_lines, events = pre[rel]
        info = FileInfo(rel)
        info.comments, info.code_lines, info.tokens = comments, code_lines, toks
        info.includes = [r for r in (resolve(rel, inc) for inc in includes) if r]
        info.spec = set()
        # specialization constants: `layout(constant_id = N) [qualifiers] TYPE NAME = default;`
        for j, t in enumerate(toks):
            if t.s == "constant_id":
                k = j
                while k < len(toks) and toks[k].s != ")":
                    k += 1
                k += 1
                while k < len(toks) and toks[k].s in QUALIFIERS:
                    k += 1
                if k + 1 < len(toks):
                    info.spec.add(toks[k + 1].s)
        prog.files[rel] = info
        if rel in instances:
            for k, snap in enumerate(instances[rel]):
                table = dict(prog.macros)
                table.update(snap)
                alias, quals = aliases(table)
                Parser(prog, toks, rel, macros=table, alias=alias, instance=k).top(info)
        else:
            Parser(prog, toks, rel).top(info)
    return prog, rels


# ---------------------------------------------------------------------------------------------
# Annotations and the pending list.
ANNOT = re.compile(r"\bnan-(safe|unguarded)(?:\s+in\s+\[\s*([^\],]+),\s*([^\]]+)\])?:(.*)")


def annotations(info):
    """line of code -> (kind, reason, comment line, range or None)"""
    out = {}
    for line, text in sorted(info.comments.items()):
        m = ANNOT.search(text)
        if not m:
            continue
        target = line
        reason = m.group(4).strip()
        if line not in info.code_lines:
            target = line + 1
            while target not in info.code_lines and target < line + 50:
                if target in info.comments and reason:  # the reason goes on
                    reason += " " + info.comments[target].strip()
                target += 1
        rng = (float(m.group(2)), float(m.group(3))) if m.group(2) else None
        out[target] = (m.group(1), reason, line, rng)
    return out


def read_pending(path):
    """FILE:LINE: `CALL`: REASON per line (the call is optional): (file, line) -> (call, reason)."""
    entries, errors = {}, []
    if path is None or not os.path.exists(path):
        return entries, errors
    name = os.path.basename(path)
    for k, raw in enumerate(open(path, encoding="utf-8").read().splitlines(), 1):
        s = raw.strip()
        if not s or s.startswith("#"):
            continue
        m = re.match(r"^(\S+?):(\d+):\s*(?:`([^`]*)`:?\s*)?(.*)$", s)
        if not m or not m.group(4).strip():
            errors.append(f"FAIL {name}:{k}: expected FILE:LINE: `CALL`: REASON")
            continue
        key = (m.group(1), int(m.group(2)))
        if key in entries:
            errors.append(f"FAIL {name}:{k}: {m.group(1)}:{m.group(2)} is listed twice")
        entries[key] = (m.group(3), m.group(4).strip())
    return entries, errors


def match_pending(pending, open_lines):
    """Which finding lines each pending entry covers: its own line when a finding there has its call
    (or it names none), else the one line of its file whose finding has that call (the line moved).
    Returns {(file, line): entry key} and the moves."""
    covered, moves = {}, []
    for key, (call, reason) in sorted(pending.items()):
        calls = open_lines.get(key)
        if calls is not None and (call is None or call in calls):
            covered[key] = key
    for key, (call, reason) in sorted(pending.items()):
        if key in covered.values() or call is None:
            continue
        cands = [k for k, calls in open_lines.items() if k[0] == key[0] and call in calls and k not in covered]
        if len(cands) == 1:
            covered[cands[0]] = key
            moves.append((key, cands[0][1]))
    return covered, moves


def check(root, pending_path, verbose=False, out=print):
    """Runs the check; returns (ok, summary dict)."""
    prog, rels = load(root)
    an = Analyzer(prog)
    notes = {rel: annotations(prog.files[rel]) for rel in rels}
    for rel in rels:
        for line, (kind, reason, cline, rng) in notes[rel].items():
            if kind == "safe":
                an.asserts[(rel, line)] = rng
            else:
                an.left_undefined.add((rel, line))
    an.analyse()
    pending, errors = read_pending(pending_path)
    by_line = {}
    for (file, line, call), f in sorted(an.findings.items(), key=lambda x: (x[0][0], x[0][1])):
        by_line.setdefault((file, line), []).append(f)
    unguarded, used_notes = [], set()
    counts = {"safe": 0, "unguarded": 0}
    open_lines = {}
    for (file, line), fs in sorted(by_line.items()):
        if notes.get(file, {}).get(line):
            used_notes.add((file, line))
        else:
            open_lines[(file, line)] = {f.call for f in fs}
    covered, moves = match_pending(pending, open_lines)
    used_pending = set(covered.values())
    for (file, line), calls in sorted(open_lines.items()):
        if (file, line) in covered:
            if verbose:
                for f in by_line[(file, line)]:
                    out(f"pending {file}:{line}: {f.call}: {pending[covered[(file, line)]][1]}")
            continue
        unguarded.extend(by_line[(file, line)])
    for key, line in moves:
        out(f"note: the pending entry {key[0]}:{key[1]} is now at line {line}: update the list")
    for f in unguarded:
        parts = [f"argument {j} `{text}` may be NaN: {why}" for j, (text, why) in sorted(f.issues.items())]
        out(f"UNGUARDED {f.file}:{f.line}: {f.call}: " + "; ".join(parts))
    stale = 0
    for rel in rels:
        for line, (kind, reason, cline, rng) in sorted(notes[rel].items()):
            if not reason:
                errors.append(f"FAIL {rel}:{cline}: a nan-{kind} annotation without a reason")
            if (rel, line) not in used_notes and (rel, line) not in an.used_asserts:
                stale += 1
                errors.append(f"FAIL {rel}:{cline}: stale nan-{kind} annotation: line {line} has no call it is "
                              "needed for")
            else:
                counts[kind] += 1
                if verbose:
                    what = f" in [{rng[0]:g}, {rng[1]:g}]" if rng else ""
                    out(f"annotated {rel}:{line}: nan-{kind}{what}: {reason}")
    for key in sorted(pending):
        if key not in used_pending:
            stale += 1
            errors.append(f"FAIL pending {key[0]}:{key[1]}: no unannotated finding there any more (nor its call "
                          "elsewhere in the file): remove the entry")
    for e in errors:
        out(e)
    if verbose:
        for u in sorted(an.unresolved):
            out(f"note: unresolved {u}")
    total = len(an.checked)
    proven = sum(1 for k, v in an.checked.items() if v)
    annotated = sum(len(fs) for key, fs in by_line.items() if key in used_notes)
    pending_calls = sum(len(by_line[key]) for key in covered)
    out(f"{total} calls of min, max, clamp, step and smoothstep in {len(rels)} files: {proven} proven not NaN, "
        f"{annotated} on annotated lines, {pending_calls} pending, {len(unguarded)} unguarded")
    out(f"{counts['safe'] + counts['unguarded']} annotations, each with its reason ({counts['safe']} nan-safe, "
        f"{counts['unguarded']} nan-unguarded); {len(used_pending)} pending entries in "
        f"{os.path.basename(pending_path) if pending_path else 'no pending list'}")
    ok = not unguarded and not errors
    out(f"{len(unguarded)} unguarded, {stale} stale, {len(errors) - stale} malformed: {'PASS' if ok else 'FAIL'}")
    return ok, {"unguarded": unguarded, "errors": errors, "findings": an.findings}


# ---------------------------------------------------------------------------------------------
# Self-test: planted unguarded calls and broken annotations, each of which must be reported.
# (what is planted, file, text, its replacement, what the check must print: a regular expression).
# Each replaces text within one line, so that no other line moves; the copy with nothing planted
# passes, so whatever a plant makes the check print comes from it.
PLANTS = [
    ("srgbEncode without finiteOr", "shaders/include/colour.glsl",
     "const float c = clamp(finiteOr(linear, 0.0), 0.0, 1.0);", "const float c = clamp(linear, 0.0, 1.0);",
     r"UNGUARDED shaders/include/colour\.glsl:\d+: clamp\(linear, 0\.0, 1\.0\): argument 1 `linear` may be NaN"),
    ("the tone map's finiteOr after the exposure removed", "shaders/tonemap.frag",
     "const vec3 linear = finiteOr(texel * push.exposure, 0.0);", "const vec3 linear = texel * push.exposure;",
     r"UNGUARDED shaders/tonemap\.frag:\d+: clamp\(linear, vec3\(0\.0\), vec3\(1\.0\)\)"),
    ("acesFilmic's cap raised to 1e30, where its squares overflow and inf / inf is NaN",
     "shaders/include/colour.glsl", "const float c = clamp(finiteOr(x, 0.0), 0.0, 64.0);",
     "const float c = clamp(finiteOr(x, 0.0), 0.0, 1e30);",
     r"UNGUARDED shaders/include/colour\.glsl:\d+: clamp\(c \* \(2\.51 \* c \+ 0\.03\).*inf / inf"),
    ("PBR Neutral without its return for a dark peak (newPeak / peak is then 0 / 0)",
     "shaders/include/colour.glsl", "if (peak < kStart) return max(c, vec3(0.0));",
     "if (false) return max(c, vec3(0.0));",
     r"UNGUARDED shaders/include/colour\.glsl:\d+: clamp\(mix\(c, vec3\(newPeak\), g\)"),
    ("cookTorrance without the bit test of its base colour", "shaders/include/brdf_functions.glsl",
     "!BRDF_ALL_FINITE(baseColour) ||", "false ||",
     r"UNGUARDED shaders/include/brdf_functions\.glsl:\d+: clamp\(baseColour, real3\(0\.0\), real3\(1\.0\)\)"),
    ("pbr.frag's roughness no longer vouched for (a push constant times a texture read)", "shaders/pbr.frag",
     "const float r = clamp(roughness, kMinPerceptualRoughness, 1.0); // nan-safe: as the metallic above\n"
     "        const vec3 F0",
     "const float r = clamp(roughness, kMinPerceptualRoughness, 1.0);\n        const vec3 F0",
     r"UNGUARDED shaders/pbr\.frag:\d+: clamp\(roughness, kMinPerceptualRoughness, 1\.0\)"),
    ("pbr.frag's metallic clamped without its reason", "shaders/pbr.frag",
     "const float metal = clamp(metallic, 0.0, 1.0); // nan-safe: the parser's [0, 1] factor times an 8-bit texture read",
     "const float metal = clamp(metallic, 0.0, 1.0);",
     r"UNGUARDED shaders/pbr\.frag:\d+: clamp\(metallic, 0\.0, 1\.0\)"),
    ("a value vouched for no longer", "shaders/numerics.comp",
     "// nan-safe in [0, 1]: u.x is in [0, 1)", "// u.x is in [0, 1)",
     r"UNGUARDED shaders/numerics\.comp:\d+: max\(1\.0 - cosThetaH \* cosThetaH, 0\.0\)"),
    ("clamp of a vertex input", "shaders/particle.vert",
     "gl_PointSize = 1.0;", "gl_PointSize = clamp(velocity.x, 0.0, 1.0);",
     r"UNGUARDED shaders/particle\.vert:\d+: clamp\(velocity\.x, 0\.0, 1\.0\): argument 1 `velocity\.x` may be "
     r"NaN: shader input `velocity`"),
    ("max of a texture read", "shaders/model.frag", "max(dot(n, toLight), 0.0)", "max(texture(albedo, uv).g, 0.0)",
     r"UNGUARDED shaders/model\.frag:\d+: max\(texture\(albedo, uv\)\.g, 0\.0\): .*texture or image read"),
    ("isnan() taken as a guard", "shaders/particle.vert",
     "gl_PointSize = 1.0;", "gl_PointSize = isnan(velocity.x) ? 1.0 : step(velocity.x, 1.0);",
     r"UNGUARDED shaders/particle\.vert:\d+: step\(velocity\.x, 1\.0\)"),
    ("a comparison taken as a guard", "shaders/particle.vert",
     "gl_PointSize = 1.0;", "gl_PointSize = velocity.x > 0.0 ? min(velocity.x, 1.0) : 1.0;",
     r"UNGUARDED shaders/particle\.vert:\d+: min\(velocity\.x, 1\.0\)"),
    ("a NaN only from the loop's second pass", "shaders/particle.vert",
     "gl_PointSize = 1.0;", "for (int k = 0; k < 3; ++k) gl_PointSize = min(sqrt(-float(k)), 1.0);",
     r"UNGUARDED shaders/particle\.vert:\d+: min\(sqrt\(-float\(k\)\), 1\.0\).*sqrt of a value that may be negative"),
    ("a min inside a macro, reported where it is used", "shaders/particle.vert",
     "gl_PointSize = 1.0;", "gl_PointSize = BRDF_SATURATE(velocity.x);",
     r"UNGUARDED shaders/particle\.vert:\d+: min\(\(velocity\.x\), real\(65504\.0\)\)"),
    ("an annotation without a reason", "shaders/particle.vert",
     "gl_PointSize = 1.0;", "gl_PointSize = clamp(velocity.x, 0.0, 1.0); // nan-safe:",
     r"FAIL shaders/particle\.vert:\d+: a nan-safe annotation without a reason"),
    ("an annotation on a line that needs none", "shaders/include/colour.glsl",
     "const float c = clamp(finiteOr(linear, 0.0), 0.0, 1.0);",
     "const float c = clamp(finiteOr(linear, 0.0), 0.0, 1.0); // nan-safe: finiteOr's",
     r"FAIL shaders/include/colour\.glsl:\d+: stale nan-safe annotation"),
    ("a pending finding fixed", "shaders/include/colour.glsl",
     "log2(max(x, 5.96046448e-8))", "log2(max(finiteOr(x, 0.0), 5.96046448e-8))",
     r"FAIL pending shaders/include/colour\.glsl:\d+: no unannotated finding there any more"),
    ("a pending entry for a line with no finding", None, None, "shaders/include/finite.glsl:10: nothing here",
     r"FAIL pending shaders/include/finite\.glsl:10: no unannotated finding there any more"),
    ("a pending entry without a reason", None, None, "shaders/include/colour.glsl:12:",
     r"FAIL nan_guard_pending\.txt:\d+: expected FILE:LINE: `CALL`: REASON"),
]


def self_test(root, pending_path):
    src = os.path.join(root, "shaders")
    caught = 0
    with tempfile.TemporaryDirectory() as tmp:
        base = os.path.join(tmp, "base")
        shutil.copytree(src, os.path.join(base, "shaders"))
        lines = []
        ok, _ = check(base, pending_path, out=lines.append)
        if not ok:
            print("FAIL the copy with nothing planted does not pass:")
            print("\n".join("  " + x for x in lines))
            return False
        for name, rel, text, replacement, expect in PLANTS:
            case = os.path.join(tmp, "case")
            if os.path.exists(case):
                shutil.rmtree(case)
            shutil.copytree(src, os.path.join(case, "shaders"))
            pend = pending_path
            if rel is None:  # a line added to the pending list
                pend = os.path.join(tmp, "nan_guard_pending.txt")
                body = open(pending_path, encoding="utf-8").read() if os.path.exists(pending_path) else ""
                open(pend, "w", encoding="utf-8").write(body + replacement + "\n")
            else:
                path = os.path.join(case, rel)
                body = open(path, encoding="utf-8").read()
                if body.count(text) != 1:
                    print(f"FAIL {name}: the text to replace occurs {body.count(text)} times in {rel}")
                    continue
                open(path, "w", encoding="utf-8").write(body.replace(text, replacement))
            lines = []
            try:
                ok, _ = check(case, pend, out=lines.append)
            except Exception as e:  # noqa: BLE001 -- a plant the check cannot read is a failure too
                print(f"FAIL {name}: the check stopped: {type(e).__name__}: {e}")
                continue
            hit = [x for x in lines if re.match(expect, x)]
            if ok or not hit:
                print(f"FAIL {name}: not reported (expected {expect!r}); the check said:")
                print("\n".join("  " + x for x in lines[-8:]))
                continue
            caught += 1
            print(f"caught: {name}:\n  {hit[0]}")
    print(f"nan guard self-test: {caught} of {len(PLANTS)} planted cases caught; the copy without one passes")
    return caught == len(PLANTS)


def main(argv):
    import argparse
    ap = argparse.ArgumentParser(description="Every min, max, clamp, step and smoothstep in the shaders is "
                                 "guarded against NaN, annotated with its reason, or pending.")
    ap.add_argument("root", nargs="?", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."),
                    help="the source tree (its shaders/ folder is read)")
    ap.add_argument("--pending", help="the pending list (default ROOT/tests/data/nan_guard_pending.txt)")
    ap.add_argument("--self-test", action="store_true", help="plant unguarded calls in copies; each must be reported")
    ap.add_argument("--verbose", action="store_true", help="list the annotations and pending findings too")
    a = ap.parse_args(argv)
    root = os.path.abspath(a.root)
    pending = os.path.abspath(a.pending) if a.pending else os.path.join(root, "tests", "data", "nan_guard_pending.txt")
    if a.self_test:
        return 0 if self_test(root, pending) else 1
    ok, _ = check(root, pending, verbose=a.verbose)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
