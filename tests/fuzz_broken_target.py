"""A deliberately broken triangulator for the fuzz harness tests: it drops the last triangle."""
from earclip_exact import triangulate


def drop_last(rings):
    return triangulate(rings).triangles[:-1].tolist()
