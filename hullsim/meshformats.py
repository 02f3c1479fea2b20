"""The parsers of the mesh formats :mod:`hullsim.meshio` reads: STL (binary and ASCII), OBJ,
PLY and OFF.

Each ``_read_<format>(data, where)`` parses the raw (decompressed) bytes of one file into
``(vertices, faces)``: float64 ``(n, 3)`` and int64 ``(m, 3)`` arrays, polygons split into
triangle fans, nothing merged and nothing dropped, every count within :mod:`hullsim.limits`
and every way the file can lie refused as a :class:`HullsimError` in one line naming the
file.  :func:`hullsim.meshio.read_mesh` picks the reader by suffix and applies the checks
every format shares.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any, NoReturn

import numpy as np

from hullsim import limits
from hullsim.errors import HullsimError


def _fan(poly: list[int]) -> list[list[int]]:
    """A polygon's triangle fan (about its first vertex)."""
    return [[poly[0], poly[k], poly[k + 1]] for k in range(1, len(poly) - 1)]


def _show(token: bytes) -> str:
    """A token as it can be printed in a message (non-text bytes escaped, cut short)."""
    text = token.decode("ascii", "backslashreplace")
    return repr(text if len(text) <= 24 else text[:24] + "...")


def _line_of(data: bytes, offset: int) -> int:
    return data.count(b"\n", 0, offset) + 1


# ----------------------------------------------------------------------------- STL

_BOM = b"\xef\xbb\xbf"
_STL_BINARY = np.dtype([("normal", "<f4", 3), ("vertices", "<f4", (3, 3)), ("attr", "<u2")])
#: One ASCII facet: 21 tokens; the keyword at each keyword position (None: a number).
_STL_FACET = [b"facet", b"normal", None, None, None, b"outer", b"loop"]
_STL_FACET += [b"vertex", None, None, None] * 3 + [b"endloop", b"endfacet"]
_STL_NUMBERS = [k for k, w in enumerate(_STL_FACET) if w is None]
_STL_SOLID = re.compile(rb"^[ \t]*(end)?solid\b[^\n]*", re.MULTILINE)


def _read_stl(data: bytes, where: str) -> tuple[np.ndarray, np.ndarray]:
    """A binary or an ASCII STL.

    A file is binary when its size is exactly what its 84-byte header's triangle count
    says (80 bytes of header, a uint32 count, 50 bytes per triangle), as trimesh decides;
    otherwise it is ASCII when it begins with ``solid`` and reads as text, and otherwise
    a binary STL whose size disagrees with its count (truncated, or a wrong count).
    """
    n = len(data)
    count = int.from_bytes(data[80:84], "little") if n >= 84 else None
    if count is not None and n == 84 + _STL_BINARY.itemsize * count:
        count = limits.MESH_TRIANGLES.check(count, "the binary STL's triangle count", where)
        tri = np.frombuffer(data, _STL_BINARY, count, 84)["vertices"].astype(np.float64)
        return tri.reshape(-1, 3), np.arange(3 * count, dtype=np.int64).reshape(-1, 3)
    if data.startswith(_BOM):
        data = data[len(_BOM) :]
    head = data[:4096]
    texty = sum(b < 9 or 13 < b < 32 or b > 126 for b in head) <= 0.05 * len(head)
    if data.lstrip()[:5].lower() == b"solid" and (texty or b"facet" in head.lower()):
        return _read_stl_ascii(data, where)
    if texty and n:
        raise HullsimError(
            "not an STL file: it is text, but an ASCII STL begins with 'solid'", where
        )
    if count is None:
        raise HullsimError(
            f"not an STL file: {n} bytes, shorter than a binary STL's 84-byte header "
            "(and not an ASCII STL, which begins with 'solid')",
            where,
        )
    size = 84 + _STL_BINARY.itemsize * count
    held, rest = divmod(n - 84, _STL_BINARY.itemsize)
    if rest == 0 and held < count:
        raise HullsimError(
            f"binary STL is truncated, or its triangle count is wrong: the header says "
            f"{count:,} triangles ({size:,} bytes), but the file's {n:,} bytes hold {held:,}",
            where,
        )
    if rest == 0:
        raise HullsimError(
            f"binary STL's triangle count disagrees with its size: the header says "
            f"{count:,} triangles, but its {n:,} bytes hold {held:,}",
            where,
        )
    if n < size:
        raise HullsimError(
            f"binary STL is truncated: the header says {count:,} triangles "
            f"({size:,} bytes), but the file has {n:,} bytes and ends inside triangle "
            f"{held + 1:,}",
            where,
        )
    raise HullsimError(
        f"binary STL's size disagrees with its header: {count:,} triangles take {size:,} "
        f"bytes, but the file has {n:,}, not a whole number of 50-byte triangles "
        "(corrupt, or not an STL)",
        where,
    )


def _read_stl_ascii(data: bytes, where: str) -> tuple[np.ndarray, np.ndarray]:
    """An ASCII STL: one or more ``solid`` ... ``endsolid`` blocks of 21-token facets."""
    low = data.lower()
    marks = list(_STL_SOLID.finditer(low))
    chunks: list[np.ndarray] = []
    pos = 0  # end of the text accounted for
    k = 0
    while k < len(marks):
        m = marks[k]
        if low[pos : m.start()].strip():
            _stl_garbage(data, pos, "text outside 'solid' ... 'endsolid'", where)
        if m.group(1):  # an endsolid with no solid before it
            raise HullsimError(
                f"ASCII STL has garbage at line {_line_of(data, m.start())}: "
                "'endsolid' without a 'solid' before it",
                where,
            )
        end = marks[k + 1] if k + 1 < len(marks) else None
        if end is not None and not end.group(1):
            raise HullsimError(
                f"ASCII STL has garbage at line {_line_of(data, end.start())}: a new "
                "'solid' begins before the previous one's 'endsolid'",
                where,
            )
        stop = end.start() if end is not None else len(low)
        chunks.append(_stl_facets(low, m.end(), stop, end is None, data, where))
        pos = end.end() if end is not None else len(low)
        k += 2
    if not marks:
        raise HullsimError("not an ASCII STL: it has no 'solid' line", where)
    if low[pos:].strip():
        _stl_garbage(data, pos, "text after the last 'endsolid'", where)
    tri = np.concatenate(chunks) if chunks else np.zeros((0, 9))
    return tri.reshape(-1, 3), np.arange(len(tri) * 3, dtype=np.int64).reshape(-1, 3)


def _stl_garbage(data: bytes, pos: int, what: str, where: str) -> None:
    at = pos + len(data[pos:]) - len(data[pos:].lstrip())
    raise HullsimError(
        f"ASCII STL has garbage at line {_line_of(data, at)}: {what} "
        f"({_show(data[at:].split()[0])})",
        where,
    )


def _stl_facets(
    low: bytes, start: int, stop: int, cut: bool, data: bytes, where: str
) -> np.ndarray:
    """The (n, 9) vertex coordinates of the facets in ``low[start:stop]``.

    ``cut``: no ``endsolid`` follows (the file ends inside this solid).
    """
    tokens = low[start:stop].split()
    n, rest = divmod(len(tokens), len(_STL_FACET))
    nums = None if rest else _stl_fast(tokens, n)
    if nums is None:
        # something breaks the facet pattern: name the first token that does
        _stl_diagnose(tokens, low, start, stop, cut, data, where)
        if rest:
            last = _line_of(data, start + len(low[start:stop].rstrip()))
            if cut:
                raise HullsimError(
                    f"ASCII STL is cut off at line {last}: the file ends inside facet {n + 1:,}",
                    where,
                )
            raise HullsimError(
                f"ASCII STL's facet {n + 1:,} is incomplete at line {last}, before 'endsolid'",
                where,
            )
        width = len(_STL_FACET)
        nums = np.array(
            [float(tokens[f * width + j]) for f in range(n) for j in _STL_NUMBERS]
        ).reshape(n, len(_STL_NUMBERS))
    if cut:
        raise HullsimError(
            f"ASCII STL is cut off: the file ends after facet {n:,} with no 'endsolid'", where
        )
    return nums[:, 3:]


def _stl_fast(tokens: list[bytes], n: int) -> np.ndarray | None:
    """The facets' numbers, column by column; None if any token is out of pattern."""
    width = len(_STL_FACET)
    for j, w in enumerate(_STL_FACET):
        if w is not None and tokens[j::width].count(w) != n:
            return None
    try:
        cols = [list(map(float, tokens[j::width])) for j in _STL_NUMBERS]
    except ValueError:
        return None
    return np.array(cols, dtype=np.float64).T.reshape(n, len(_STL_NUMBERS))


def _stl_diagnose(
    tokens: list[bytes], low: bytes, start: int, stop: int, cut: bool, data: bytes, where: str
) -> None:
    """Raise on the first token that is not what an ASCII STL facet has there.

    A wrong last token of a file with no ``endsolid`` is a word cut in two.
    """
    for t, m in enumerate(re.finditer(rb"\S+", low[start:stop])):
        facet, j = divmod(t, len(_STL_FACET))
        want, tok = _STL_FACET[j], tokens[t]
        if want is None:
            try:
                float(tok)
                continue
            except ValueError:
                problem = "is not a number"
        elif tok == want:
            continue
        else:
            problem = f"where {want.decode()!r} belongs"
        at = start + m.start()
        if cut and t == len(tokens) - 1:
            raise HullsimError(
                f"ASCII STL is cut off at line {_line_of(data, at)}: the file ends inside "
                f"facet {facet + 1:,}",
                where,
            )
        raise HullsimError(
            f"ASCII STL has garbage at line {_line_of(data, at)}, in facet {facet + 1:,}: "
            f"{_show(data[at : at + len(tok)])} {problem}",
            where,
        )


# ----------------------------------------------------------------------------- OBJ

#: OBJ statements that carry no surface triangles (read and ignored).
_OBJ_IGNORED = {
    b"vt", b"vn", b"vp", b"g", b"o", b"s", b"mg", b"usemtl", b"mtllib", b"l", b"p",
    b"cstype", b"deg", b"bmat", b"step", b"curv", b"curv2", b"surf", b"parm", b"trim",
    b"hole", b"scrv", b"sp", b"end", b"con", b"bevel", b"c_interp", b"d_interp", b"lod",
    b"shadow_obj", b"trace_obj", b"ctech", b"stech", b"maplib", b"usemap", b"call", b"csh",
}  # fmt: skip


def _read_obj(data: bytes, where: str) -> tuple[np.ndarray, np.ndarray]:
    """A Wavefront OBJ: ``v x y z`` vertices and ``f`` polygons (1-based or negative)."""
    verts: list[tuple[float, float, float]] = []
    faces: list[list[int]] = []
    for lineno, raw in enumerate(data.split(b"\n"), 1):
        parts = raw.split(b"#", 1)[0].split()
        if not parts:
            continue
        kw = parts[0]
        if kw == b"v":
            try:
                verts.append((float(parts[1]), float(parts[2]), float(parts[3])))
            except (IndexError, ValueError):
                raise HullsimError(
                    f"OBJ line {lineno}: a vertex needs three numbers x y z, got "
                    f"{_show(raw.strip())}",
                    where,
                ) from None
        elif kw == b"f":
            poly = []
            for p in parts[1:]:
                try:
                    i = int(p.split(b"/", 1)[0])
                except ValueError:
                    i = None
                if i is None or i == 0:
                    raise HullsimError(
                        f"OBJ line {lineno}: {_show(p)} is not a vertex index "
                        "(1, 2, ... or -1 for the last vertex)",
                        where,
                    )
                if i < 0 and len(verts) + i < 0:
                    raise HullsimError(
                        f"OBJ line {lineno}: vertex index {i} reaches before the first vertex "
                        f"({len(verts):,} are defined above it)",
                        where,
                    )
                poly.append(i - 1 if i > 0 else len(verts) + i)
            if len(poly) < 3:
                raise HullsimError(
                    f"OBJ line {lineno}: a face needs at least 3 vertices, got {len(poly)}",
                    where,
                )
            faces.extend(_fan(poly))
            if len(faces) > limits.MESH_TRIANGLES.maximum:
                limits.MESH_TRIANGLES.check(len(faces), "the OBJ mesh's triangle count", where)
        elif kw not in _OBJ_IGNORED:
            raise HullsimError(
                f"OBJ has garbage at line {lineno}: {_show(kw)} is not an OBJ statement", where
            )
    return _arrays(verts, faces)


def _arrays(
    verts: Sequence[Sequence[float]], faces: Sequence[Sequence[int]]
) -> tuple[np.ndarray, np.ndarray]:
    v = np.array(verts, dtype=np.float64).reshape(-1, 3)
    return v, np.array(faces, dtype=np.int64).reshape(-1, 3)


# ----------------------------------------------------------------------------- OFF


def _read_off(data: bytes, where: str) -> tuple[np.ndarray, np.ndarray]:
    """An OFF file: ``OFF``, ``nv nf ne``, nv vertex lines, nf polygon lines.

    Colour and normal variants (``COFF``, ``NOFF``, ``CNOFF``, ``STOFF``) are read for
    their coordinates; extra numbers on a line (colours) are ignored.
    """
    lines = [
        (k, p) for k, raw in enumerate(data.split(b"\n"), 1) if (p := raw.split(b"#", 1)[0].split())
    ]
    if not lines or not re.fullmatch(rb"(st)?c?n?off", lines[0][1][0].lower()):
        raise HullsimError("not an OFF file: it must begin with 'OFF'", where)
    head = lines[0][1][1:]
    if head[:1] == [b"BINARY"] or (len(lines) > 1 and lines[1][1][:1] == [b"BINARY"]):
        raise HullsimError("binary OFF is not supported: write it as text OFF", where)
    rest = 1
    if not head:
        if len(lines) < 2:
            raise HullsimError("OFF is cut off: it ends before its counts line", where)
        head, rest = lines[1][1], 2
    counts_line = lines[rest - 1][0]
    try:
        nv, nf = int(head[0]), int(head[1])
        if nv < 0 or nf < 0:
            raise ValueError
    except (IndexError, ValueError):
        raise HullsimError(
            f"OFF line {counts_line}: expected the counts 'vertices faces edges', "
            f"got {_show(b' '.join(head))}",
            where,
        ) from None
    nv = limits.MESH_VERTICES.check(nv, "the OFF header's vertex count", where)
    nf = limits.MESH_TRIANGLES.check(nf, "the OFF header's face count", where)
    body = lines[rest:]
    if len(body) < nv + nf:
        what = f"vertex {len(body) + 1:,}" if len(body) < nv else f"face {len(body) - nv + 1:,}"
        raise HullsimError(
            f"OFF is cut off: its header (line {counts_line}) says {nv:,} vertices and "
            f"{nf:,} faces, but the file ends before {what}",
            where,
        )
    if len(body) > nv + nf:
        raise HullsimError(
            f"OFF's counts disagree with its data: its header (line {counts_line}) says "
            f"{nv:,} vertices and {nf:,} faces, but {len(body) - nv - nf:,} more "
            f"line{'s' if len(body) - nv - nf > 1 else ''} follow the last face "
            f"(line {body[nv + nf][0]})",
            where,
        )
    verts = []
    for lineno, p in body[:nv]:
        try:
            verts.append((float(p[0]), float(p[1]), float(p[2])))
        except (IndexError, ValueError):
            raise HullsimError(
                f"OFF line {lineno}: a vertex needs three numbers x y z, got {_show(b' '.join(p))}",
                where,
            ) from None
    faces: list[list[int]] = []
    for lineno, p in body[nv:]:
        try:
            k = int(p[0])
            poly = [int(i) for i in p[1 : 1 + k]]
            if k < 3 or len(poly) < k:
                raise ValueError
        except ValueError:
            raise HullsimError(
                f"OFF line {lineno}: a face needs a vertex count of at least 3 and that many "
                f"vertex indices, got {_show(b' '.join(p))}",
                where,
            ) from None
        faces.extend(_fan(poly))
    return _arrays(verts, faces)


# ----------------------------------------------------------------------------- PLY

#: A PLY property: its name, its numpy type (a list's count type) and a list's item type
#: (None for a scalar property).
_PlyProperty = tuple[bytes, str, str | None]
#: A PLY element of the header: its name, its count and its properties.
_PlyElement = tuple[bytes, int, list[_PlyProperty]]
#: The data of a PLY file: per element, per property, an array or a list of the items'
#: values (numbers, or lists of numbers for a list property).
_PlyData = dict[bytes, dict[bytes, Any]]

_PLY_TYPES = {
    b"char": "i1", b"int8": "i1", b"uchar": "u1", b"uint8": "u1",
    b"short": "i2", b"int16": "i2", b"ushort": "u2", b"uint16": "u2",
    b"int": "i4", b"int32": "i4", b"uint": "u4", b"uint32": "u4",
    b"float": "f4", b"float32": "f4", b"double": "f8", b"float64": "f8",
}  # fmt: skip


def _read_ply(data: bytes, where: str) -> tuple[np.ndarray, np.ndarray]:
    """A PLY file, ASCII or binary (either byte order): its vertex x, y, z and its faces.

    Every element of the header is read in turn (so that the data of each is checked
    against its count), and the data must end where the last element does.
    """
    if not data.startswith(b"ply"):
        raise HullsimError("not a PLY file: it must begin with 'ply'", where)
    end = re.search(rb"\bend_header[ \t]*\r?\n", data)
    if end is None:
        raise HullsimError("PLY header is cut off: no 'end_header' line", where)
    fmt, elements = _ply_header(data[: end.start()], where)
    key = _ply_check_elements(elements, where)
    body = data[end.end() :]
    reader = _ply_ascii if fmt == "ascii" else _ply_binary
    values = reader(body, fmt, elements, where)
    vx = values[b"vertex"]
    verts = np.column_stack([np.asarray(vx[c], dtype=np.float64) for c in (b"x", b"y", b"z")])
    return verts, _ply_triangles(values[b"face"][key], where)


def _ply_header(header: bytes, where: str) -> tuple[str, list[_PlyElement]]:
    """The format (``"ascii"``, ``"<"`` or ``">"``) and the elements of a PLY header (its
    text before ``end_header``)."""
    fmt = None
    elements: list[_PlyElement] = []
    for lineno, raw in enumerate(header.split(b"\n")[1:], 2):
        p = raw.split()
        if not p or p[0] in (b"comment", b"obj_info"):
            continue
        try:
            if p[0] == b"format":
                fmt = {b"ascii": "ascii", b"binary_little_endian": "<", b"binary_big_endian": ">"}[
                    p[1]
                ]
            elif p[0] == b"element":
                elements.append((p[1], int(p[2]), []))
                if elements[-1][1] < 0:
                    raise ValueError
            elif p[0] == b"property" and p[1] == b"list":
                elements[-1][2].append((p[4], _PLY_TYPES[p[2]], _PLY_TYPES[p[3]]))
            elif p[0] == b"property":
                elements[-1][2].append((p[2], _PLY_TYPES[p[1]], None))
            else:
                raise ValueError
        except (IndexError, KeyError, ValueError):
            raise HullsimError(
                f"PLY header line {lineno} is malformed: {_show(raw.strip())}", where
            ) from None
    if fmt is None:
        raise HullsimError("PLY header has no 'format' line", where)
    return fmt, elements


def _ply_check_elements(elements: list[_PlyElement], where: str) -> bytes:
    """Check that a PLY header has vertices with x, y, z and faces with a list of vertex
    indices, each count within its limit; returns the name of the faces' list."""
    names = [e[0] for e in elements]
    for need in (b"vertex", b"face"):
        if need not in names:
            raise HullsimError(f"PLY has no '{need.decode()}' element", where)
    for name, count, _ in elements:
        big = limits.MESH_VERTICES if name == b"vertex" else limits.MESH_TRIANGLES
        big.check(count, f"the PLY header's {name.decode(errors='replace')} count", where)
    vprops = [p[0] for p in elements[names.index(b"vertex")][2]]
    if not all(c in vprops for c in (b"x", b"y", b"z")):
        raise HullsimError("PLY's vertex element has no x, y and z properties", where)
    fprops = [p[0] for p in elements[names.index(b"face")][2]]
    key = next((k for k in (b"vertex_indices", b"vertex_index") if k in fprops), None)
    if key is None:
        raise HullsimError("PLY's face element has no vertex_indices list", where)
    return key


def _ply_triangles(polys: Any, where: str) -> np.ndarray:
    """The triangles (n, 3) of the PLY faces' vertex lists: an (n, k) array when every face
    has k vertices, else a list of lists; each face of k vertices is a fan of k - 2."""
    if isinstance(polys, np.ndarray):  # all of one length k: k - 2 triangles each
        idx = polys.astype(np.int64)
        if idx.shape[1] < 3 and len(idx):
            raise HullsimError(
                f"PLY's faces have {idx.shape[1]} vertices each, not 3 or more", where
            )
        first = np.repeat(idx[:, :1], max(idx.shape[1] - 2, 0), axis=1)
        return np.stack([first, idx[:, 1:-1], idx[:, 2:]], axis=-1).reshape(-1, 3)
    faces: list[list[int]] = []
    for f, poly in enumerate(polys):
        if len(poly) < 3:
            raise HullsimError(f"PLY face {f + 1} has fewer than 3 vertices", where)
        faces.extend(_fan([int(i) for i in poly]))
    return np.array(faces, dtype=np.int64).reshape(-1, 3)


def _ply_ascii(body: bytes, fmt: str, elements: list[_PlyElement], where: str) -> _PlyData:
    tokens = body.split()
    pos = 0
    out: _PlyData = {}
    for name, count, props in elements:
        label = name.decode(errors="replace")
        if not props:
            out[name] = {}
            continue
        if all(p[2] is None for p in props):  # a table of numbers: read it at once
            width = len(props)
            chunk = tokens[pos : pos + width * count]
            if len(chunk) < width * count:
                raise HullsimError(
                    f"PLY is cut off: its header says {count:,} {label} elements, but the "
                    f"data ends inside element {len(chunk) // max(width, 1) + 1:,}",
                    where,
                )
            try:
                if max(map(len, chunk), default=0) > 64:
                    raise ValueError
                arr = np.array(chunk, dtype="S64").astype(np.float64).reshape(count, width)
            except ValueError:
                bad = next(t for t in chunk if not _is_number(t))
                raise HullsimError(
                    f"PLY {label} data has garbage: {_show(bad)} is not a number", where
                ) from None
            out[name] = {p[0]: arr[:, j] for j, p in enumerate(props)}
            pos += width * count
            continue
        cols: dict[bytes, list[Any]] = {p[0]: [] for p in props}
        for item in range(count):
            for pname, _, itype in props:
                try:
                    if itype is None:
                        cols[pname].append(float(tokens[pos]))
                        pos += 1
                    else:
                        k = int(tokens[pos])
                        if k < 0:
                            raise ValueError
                        if pos + 1 + k > len(tokens):
                            raise IndexError
                        cols[pname].append([int(t) for t in tokens[pos + 1 : pos + 1 + k]])
                        pos += 1 + k
                except IndexError:
                    raise HullsimError(
                        f"PLY is cut off: its header says {count:,} {label} elements, but "
                        f"the data ends inside element {item + 1:,}",
                        where,
                    ) from None
                except ValueError:
                    raise HullsimError(
                        f"PLY {label} element {item + 1:,} has garbage: "
                        f"{_show(tokens[pos])} is not a number of its kind",
                        where,
                    ) from None
        out[name] = cols
    if pos < len(tokens):
        raise HullsimError(
            f"PLY's counts disagree with its data: {len(tokens) - pos:,} more values follow "
            "the last element its header announces",
            where,
        )
    return out


def _is_number(tok: bytes) -> bool:
    try:
        float(tok)
    except ValueError:
        return False
    return len(tok) <= 64


def _ply_binary(body: bytes, order: str, elements: list[_PlyElement], where: str) -> _PlyData:
    pos = 0
    out: _PlyData = {}
    for name, count, props in elements:
        label = name.decode(errors="replace")
        if not props:
            out[name] = {}
            continue
        fast = _ply_fixed_dtype(body, pos, order, props)
        if fast is not None and pos + fast.itemsize * count <= len(body):
            arr = np.frombuffer(body, fast, count, pos)
            lists = [f"n{j}" for j, p in enumerate(props) if p[2] is not None]
            if all((arr[f] == arr[f][:1]).all() for f in lists):
                out[name] = {p[0]: arr[f"p{j}"] for j, p in enumerate(props)}
                pos += fast.itemsize * count
                continue
        # lists of varying length, or too little data: read item by item
        cols: dict[bytes, list[Any]] = {p[0]: [] for p in props}
        for item in range(count):
            for pname, ctype, itype in props:
                size = np.dtype(ctype).itemsize
                if pos + size > len(body):
                    _ply_cut(label, count, item, where)
                val = np.frombuffer(body, order + ctype, 1, pos)[0]
                pos += size
                if itype is None:
                    cols[pname].append(val)
                    continue
                k, isz = int(val), np.dtype(itype).itemsize
                if k < 0:
                    raise HullsimError(
                        f"PLY {label} element {item + 1:,} has garbage: a list of {k} values",
                        where,
                    )
                if pos + k * isz > len(body):
                    _ply_cut(label, count, item, where)
                cols[pname].append(np.frombuffer(body, order + itype, k, pos))
                pos += k * isz
        out[name] = cols
    extra = len(body) - pos
    if extra > 0 and body[pos:] not in (b"\n", b"\r\n"):
        raise HullsimError(
            f"PLY's counts disagree with its data: {extra:,} bytes follow the last "
            "element its header announces",
            where,
        )
    return out


def _ply_fixed_dtype(
    body: bytes, pos: int, order: str, props: list[_PlyProperty]
) -> np.dtype | None:
    """The record of one element if every list in it is as long as in its first item."""
    fields: list[tuple[str, str] | tuple[str, str, tuple[int]]] = []
    at = pos
    for j, (_, ctype, itype) in enumerate(props):
        if itype is None:
            fields.append((f"p{j}", order + ctype))
            at += np.dtype(ctype).itemsize
            continue
        if at + np.dtype(ctype).itemsize > len(body):
            return None
        k = int(np.frombuffer(body, order + ctype, 1, at)[0])
        if k < 0:
            return None
        fields += [(f"n{j}", order + ctype), (f"p{j}", order + itype, (k,))]
        at += np.dtype(ctype).itemsize + k * np.dtype(itype).itemsize
    return np.dtype(fields)


def _ply_cut(label: str, count: int, item: int, where: str) -> NoReturn:
    raise HullsimError(
        f"PLY is cut off: its header says {count:,} {label} elements, but the data ends "
        f"inside element {item + 1:,}",
        where,
    )
