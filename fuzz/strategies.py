"""Hypothesis strategies for polygons, including named families of input that breaks triangulators.

Each strategy yields a list of rings (ring 0 the outer boundary, the others holes), each ring a
list of ``(x, y)`` tuples of floats (ints for the ``integer`` family). Every family except
``ill_formed`` yields polygons that are well formed under the strict rule: the winding number of
the rings (outer counter-clockwise, holes clockwise) is 0 or 1 at every point off the edges.

Input is built from small integers and nudged last (scaled by a power of two, moved a few ulps by
``nextafter``), so a failure shrinks to a few readable vertices. Use them in your own tests::

    from hypothesis import given
    from fuzz.strategies import polygons
    from earclip_exact import validate

    @given(polygons(families=["touching", "near_collinear"]))
    def test_my_triangulator(rings):
        report = validate(rings, my_triangulate(rings))
        assert report.valid, report.defects

Families
--------
simple          a box with bumps on its sides, no holes
holes           the same with star-shaped holes on a grid
near_collinear  sides that are rows of points one rounding (and a few ulps) off a line (Kettner)
collinear       exactly collinear runs on the sides and on square holes, comb teeth
duplicates      consecutive duplicate vertices, and equal points far apart (rings touching)
spikes          zero-width antennas out of the sides, slits into the region, spiked holes
touching        holes touching the outer ring and each other, at vertices and along edges
self_tangent    rings touching themselves at a vertex (bubbles on the sides, kissing holes)
spiral          a square spiral: many reflex vertices, two ears
comb            deep teeth on the sides: ears only at the teeth
tiny_holes      up to 100 tiny triangular holes
huge            a ``holes`` or ``touching`` polygon scaled by 2**k up to 1e300
tiny            the same scaled down to the subnormals
integer         coordinates that are Python ints (below 2**53)
earcut          earcut's fixtures under exact transforms (symmetries, powers of two)
ill_formed      (off by default) a hole doubled, outside the outer ring, or crossing it: w = -1
"""
from hypothesis import strategies as st

from . import shapes
from .families import ALL_FAMILIES, FAMILIES, ILL_FORMED_FAMILIES
from .fixtures import fixture_names, load_fixture

__all__ = ["FAMILIES", "ILL_FORMED_FAMILIES", "ALL_FAMILIES", "family", "polygons", "cases",
           "simple_polygons", "polygons_with_holes", "box_polygons", "kettner_polygons",
           "spiral_polygons", "ill_formed_polygons", "earcut_fixtures", "check_families"]


@st.composite
def box_polygons(draw, features=("point",), hole_shapes=(), margin=2, max_grid=3, cell=4,
                 max_depth=4, empty_cells=True):
    """Draw integer box polygons: a square with side features and a grid of holes.

    Parameters
    ----------
    features : sequence of str
        Side features to draw from (see ``fuzz.shapes.SIDE_FEATURES``); ``"slit"`` needs margin >= 2.
    hole_shapes : sequence of str
        Hole shapes to draw from (``fuzz.shapes.HOLE_SHAPES``); empty for no holes.
    margin : int
        Distance from the box to the grid of holes; 0 lets holes touch the box sides.
    max_grid, cell : int
        At most ``max_grid x max_grid`` cells of the given even size ``cell`` (at least 4).
    max_depth : int
        Largest outward depth of bumps, spikes and teeth.
    empty_cells : bool
        Whether cells of the grid may be left without a hole.

    Examples
    --------
    >>> from hypothesis import find
    >>> find(box_polygons(), lambda rings: True)
    [[(-3, -3), (3, -3), (3, 3), (-3, 3)]]
    """
    n = draw(st.integers(1 if hole_shapes else 0, max_grid)) if hole_shapes else 0
    R = (n * cell) // 2 + margin + 1 + draw(st.integers(0, 4))
    slots = shapes.slot_centres(R)
    sides = []
    for _ in range(4):
        kinds = draw(st.lists(st.sampled_from((None,) + tuple(features)), min_size=len(slots),
                              max_size=len(slots)))
        depths = draw(st.lists(st.integers(0, max_depth), min_size=len(slots), max_size=len(slots)))
        side = []
        for c, kind, h in zip(slots, kinds, depths):
            if kind is not None:
                side.extend(shapes.feature_points(kind, c, h))
        sides.append(side)
    rings = [shapes.box_ring(R, sides)]
    if n:
        r = cell // 2 - 1
        offsets = st.lists(st.tuples(st.integers(-r, r), st.integers(-r, r)), max_size=6)
        hole = st.tuples(st.sampled_from(tuple(hole_shapes)), offsets)
        cells = draw(st.lists(st.one_of(st.none(), hole) if empty_cells else hole,
                              min_size=n * n, max_size=n * n))
        rings += shapes.grid_holes(R, margin, cell, cells)
    return rings


@st.composite
def rearranged(draw, rings_strategy):
    """Apply a symmetry of the square, rotate and maybe reverse each ring, and shuffle the holes."""
    rings = draw(rings_strategy)
    rings = shapes.apply_symmetry(rings, draw(st.integers(0, 7)))
    moved = [shapes.rotate_ring(ring, draw(st.integers(0, len(ring))), draw(st.booleans()))
             for ring in rings]
    order = draw(st.permutations(range(1, len(moved))))
    return [moved[0]] + [moved[k] for k in order]


def as_floats(rings):
    return [[(float(x), float(y)) for x, y in ring] for ring in rings]


@st.composite
def scaled(draw, rings_strategy, lo, hi, as_int=False, top=996):
    """Scale drawn rings by 2**k exactly, k drawn from ``[lo, hi]`` clipped to the exact range."""
    rings = draw(rings_strategy)
    k_lo, k_hi = shapes.scale_range(rings, top=top)
    if as_int:
        k_lo = 0
    lo, hi = max(lo, k_lo), min(hi, k_hi)
    k = draw(st.integers(lo, hi)) if lo <= hi else 0
    return shapes.scale_rings(rings, k, as_int=as_int)


@st.composite
def kettner_polygons(draw):
    """Draw box polygons whose sides are rows of points one rounding and a few ulps off a line."""
    R = draw(st.integers(4, 24))
    a = draw(st.integers(1, 5))
    q = draw(st.sampled_from((3, 5, 7, 10, 11)))
    corners = [(-R, -R), (R, -R), (R, R), (-R, R)]
    ring = []
    for side in range(4):
        ring.append(tuple(map(float, corners[side])))
        ts = draw(st.lists(st.integers(-R + 1, R - 1), max_size=2 * R))
        ring.extend(shapes.tent_to_global(side, R, shapes.tent_side(R, a, q, ts)))
    rings = [ring]
    if draw(st.booleans()) and R >= 5:
        n = (2 * R - 4) // 4
        rings += shapes.grid_holes(R, 2, 4, [("star", ()) if draw(st.booleans()) else None
                                             for _ in range(min(n, 3) ** 2)])
    rings = draw(rearranged(st.just(rings)))
    moves = draw(st.lists(st.tuples(st.integers(0, 20), st.integers(0, 400), st.integers(0, 1),
                                    st.integers(-3, 3)), max_size=12))
    return shapes.nudge(rings, moves)


def spiral_polygons():
    """Square spirals with 2 to 24 arms: many reflex vertices and only two ears."""
    return st.integers(2, 24).map(lambda arms: [shapes.trace_cells(shapes.spiral_cells(arms))])


@st.composite
def duplicated(draw, rings_strategy):
    """Repeat some vertices in place, and sometimes the closing point of a ring."""
    rings = draw(rings_strategy)
    out = []
    for ring in rings:
        ring = shapes.duplicate_vertices(ring, draw(st.lists(st.integers(0, len(ring)), max_size=3)))
        out.append(ring + [ring[0]] if draw(st.booleans()) else ring)
    return out


@st.composite
def ill_formed_polygons(draw):
    """Polygons with a point of winding number -1: a hole doubled, outside, or crossing the outer ring."""
    rings = draw(box_polygons(features=("point", "flat"), hole_shapes=("star",), empty_cells=False))
    how = draw(st.sampled_from(("doubled", "outside", "crossing")))
    R = -rings[0][0][0]
    if how == "doubled":
        rings.append(shapes.rotate_ring(rings[1], draw(st.integers(0, 8)), draw(st.booleans())))
    elif how == "outside":
        far = 4 * R + 16
        rings.append([(x + far, y) for x, y in rings[1]])
    else:
        rings.append([(0, -1), (3 * R + 16, -1), (3 * R + 16, 1), (0, 1)])
    return rings


@st.composite
def earcut_fixtures(draw):
    """earcut's fixtures (the embedded well-formed ones) under exact symmetries and powers of two."""
    rings = [[tuple(p) for p in ring] for ring in load_fixture(draw(st.sampled_from(fixture_names())))]
    return draw(scaled(rearranged(st.just(rings)).map(as_floats), -30, 30))


def family(name):
    """Return the strategy of one named family (see the module docstring for the list).

    Examples
    --------
    >>> from hypothesis import find
    >>> find(family("spiral"), lambda rings: True)
    [[(0.0, 0.0), (3.0, 0.0), (3.0, 3.0), (2.0, 3.0), (2.0, 1.0), (0.0, 1.0)]]
    """
    def floats(strategy):
        return rearranged(strategy).map(as_floats)
    star_holes = ("star",)
    builders = {
        "simple": lambda: floats(box_polygons(features=("point", "flat"))),
        "holes": lambda: floats(box_polygons(features=("point", "flat"), hole_shapes=star_holes)),
        "near_collinear": kettner_polygons,
        "collinear": lambda: floats(box_polygons(features=("flat", "tooth"),
                                                 hole_shapes=("dotted_square",), max_depth=1)),
        "duplicates": lambda: floats(duplicated(box_polygons(
            features=("point", "flat", "bubble"), hole_shapes=("star", "diamond", "corner"), margin=0))),
        "spikes": lambda: floats(box_polygons(features=("spike", "slit", "point"),
                                              hole_shapes=("star_spike", "star"))),
        "touching": lambda: floats(box_polygons(features=("point", "flat", "spike"),
                                                hole_shapes=("diamond", "square", "corner", "star"),
                                                margin=0)),
        "self_tangent": lambda: floats(box_polygons(features=("bubble", "point"),
                                                    hole_shapes=("kissing", "star"))),
        "spiral": lambda: floats(spiral_polygons()),
        "comb": lambda: floats(box_polygons(features=("tooth",), max_depth=30)),
        "tiny_holes": lambda: floats(box_polygons(features=("point",), hole_shapes=("tiny",),
                                                  max_grid=10, cell=4)),
        "huge": lambda: scaled(st.one_of(family("holes"), family("touching")), 900, 996),
        "tiny": lambda: scaled(st.one_of(family("holes"), family("touching")), -1074, -1030),
        "integer": lambda: scaled(rearranged(box_polygons(features=("point", "flat", "spike"),
                                                           hole_shapes=("star", "diamond"), margin=0)),
                                  0, 48, as_int=True, top=52),
        "earcut": earcut_fixtures,
        "ill_formed": lambda: floats(ill_formed_polygons()),
    }
    if name not in builders:
        raise ValueError(f"unknown family {name!r}; expected one of {', '.join(ALL_FAMILIES)}")
    return builders[name]()


def check_families(families):
    """Return the family names as a tuple (all well-formed families when None), or raise ValueError."""
    names = FAMILIES if families is None else tuple(families)
    unknown = [f for f in names if f not in ALL_FAMILIES]
    if unknown or not names:
        raise ValueError(f"unknown families {unknown}; expected some of {', '.join(ALL_FAMILIES)}")
    return names


def cases(families=None):
    """Draw ``(family_name, rings)`` pairs from the chosen families (all well-formed ones by default)."""
    return st.one_of([family(f).map(lambda rings, f=f: (f, rings)) for f in check_families(families)])


def polygons(families=None):
    """Draw rings from the chosen families (all well-formed ones by default).

    Examples
    --------
    >>> from hypothesis import find
    >>> len(find(polygons(["holes"]), lambda rings: len(rings) >= 2))
    2
    """
    return cases(families).map(lambda case: case[1])


def simple_polygons():
    """Simple polygons without holes (the ``simple`` family)."""
    return family("simple")


def polygons_with_holes():
    """Polygons with star-shaped holes (the ``holes`` family)."""
    return family("holes")
