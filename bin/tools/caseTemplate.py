"""Shared by the tutorials that build their runs from a template/ folder.

instantiate(template, dst, subs): copy the folder template to dst (replacing
any earlier dst) and replace every key of subs (e.g. "@U@") by its value in
every file.
box_block_mesh(header, lo, hi, cells, bottom, top, sides, comment): the text
of a blockMeshDict of one hexahedral box.
"""
import shutil


def instantiate(template, dst, subs):
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(template, dst)
    for f in dst.rglob("*"):
        if f.is_file():
            text = f.read_text()
            for key, value in subs.items():
                text = text.replace(key, value)
            f.write_text(text)


def box_block_mesh(header, lo, hi, cells, bottom, top, sides, comment=""):
    """blockMeshDict of the box lo..hi [m] (x, y, z), cells (nx, ny, nz)
    uniform, after header (the FoamFile block, object blockMeshDict).
    bottom, top, sides: (patch name, patch type) of the z = lo face, the
    z = hi face and the four side faces."""
    x0, y0, z0 = (f"{v:.10g}" for v in lo)
    x1, y1, z1 = (f"{v:.10g}" for v in hi)
    patch = lambda p, faces: f"    {p[0]} {{ type {p[1]}; faces ({faces}); }}"
    return header + (f"\n// {comment}\n" if comment else "\n") + f"""vertices
(
    ({x0} {y0} {z0}) ({x1} {y0} {z0}) ({x1} {y1} {z0}) ({x0} {y1} {z0})
    ({x0} {y0} {z1}) ({x1} {y0} {z1}) ({x1} {y1} {z1}) ({x0} {y1} {z1})
);
blocks ( hex (0 1 2 3 4 5 6 7) ({cells[0]} {cells[1]} {cells[2]}) simpleGrading (1 1 1) );
boundary
(
{patch(bottom, "(0 3 2 1)")}
{patch(top, "(4 5 6 7)")}
{patch(sides, "(0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)")}
);
"""
