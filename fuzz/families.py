"""The names of the strategy families, importable without hypothesis."""

FAMILIES = ("simple", "holes", "near_collinear", "collinear", "duplicates", "spikes", "touching",
            "self_tangent", "spiral", "comb", "tiny_holes", "huge", "tiny", "integer", "earcut")
ILL_FORMED_FAMILIES = ("ill_formed",)
ALL_FAMILIES = FAMILIES + ILL_FORMED_FAMILIES
