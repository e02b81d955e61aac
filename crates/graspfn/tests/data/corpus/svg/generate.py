#!/usr/bin/env python3
"""Writes the SVG corpus of tests/svg_corpus.rs: drawings of our own making that imitate
the habits of the programs that write them (Inkscape, Illustrator, font tools, icon sets,
CAD exports). Run from this directory: python3 generate.py. The files are committed; the
test reads them, never this script."""
import math, os

HERE = os.path.dirname(os.path.abspath(__file__))
files = {}

def fmt(x):
    s = f"{x:.6f}".rstrip("0").rstrip(".")
    return "0" if s == "-0" else s

def pts(ps):
    return " ".join(f"{fmt(x)},{fmt(y)}" for x, y in ps)

def gear(cx, cy, r_out, r_in, teeth):
    ps = []
    for k in range(teeth * 2):
        r = r_out if k % 2 == 0 else r_in
        t = math.pi * k / teeth
        ps.append((cx + r * math.cos(t), cy + r * math.sin(t)))
    return ps

INK_HEAD = '''<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<!-- Created with Inkscape (http://www.inkscape.org/) -->
<svg xmlns:dc="http://purl.org/dc/elements/1.1/" xmlns:svg="http://www.w3.org/2000/svg"
   xmlns="http://www.w3.org/2000/svg"
   xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd"
   xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
   width="{w}mm" height="{h}mm" viewBox="0 0 {w} {h}" version="1.1" id="svg8"
   inkscape:version="1.2.2 (b0a8486541, 2022-12-01)" sodipodi:docname="{name}.svg">
  <sodipodi:namedview id="base" pagecolor="#ffffff" inkscape:document-units="mm" inkscape:zoom="1.4"/>
  <defs id="defs2"/>
  <metadata id="metadata5"/>
'''

def ink(name, w, h, body):
    files[f"inkscape_{name}.svg"] = INK_HEAD.format(w=w, h=h, name=name) + body + "</svg>\n"

CUT = 'style="fill:none;stroke:#ff0000;stroke-width:0.1;stroke-linecap:butt"'

ink("plate_holes", 120, 80, f'''  <g inkscape:label="Layer 1" inkscape:groupmode="layer" id="layer1" transform="translate(-10,-20)">
    <rect id="plate" {CUT} x="20" y="30" width="100" height="60" ry="5"/>
    <circle id="h1" {CUT} cx="35" cy="45" r="4"/>
    <circle id="h2" {CUT} cx="105" cy="45" r="4"/>
    <ellipse id="h3" {CUT} cx="70" cy="75" rx="12" ry="6"/>
  </g>
''')
ink("relative_commands", 60, 60, '''  <g inkscape:groupmode="layer" id="layer1">
    <path style="fill:#000000;fill-opacity:1;stroke:none" id="path10"
       d="m 10,10 h 30 c 5.5,0 10,4.5 10,10 v 10 s -5,15 -20,15 q -10,0 -15,-5 t -5,-10 z"
       inkscape:connector-curvature="0" sodipodi:nodetypes="ccccccc"/>
  </g>
''')
ink("slot_arcs", 80, 40, '''  <g inkscape:groupmode="layer" id="layer1">
    <path id="slot" style="fill:none;stroke:#000;stroke-width:0.26"
       d="m 20,10 h 40 a 10,10 0 0 1 10,10 10,10 0 0 1 -10,10 H 20 A 10,10 0 0 1 10,20 10,10 0 0 1 20,10 Z m 5,5 h 30 a 5,5 0 0 1 0,10 h -30 a 5,5 0 0 1 0,-10 z"/>
  </g>
''')
ink("px_to_mm_scale", 50, 50, '''  <g inkscape:groupmode="layer" id="layer1" transform="matrix(0.26458333,0,0,0.26458333,0,0)">
    <path style="fill:#1a1a1a" d="M 20,20 L 160,20 L 160,120 C 160,160 120,170 90,170 C 60,170 20,160 20,120 Z M 60,60 L 120,60 L 120,100 L 60,100 Z" id="path1"/>
  </g>
''')
ink("filled_logo_no_z", 100, 100, '''  <g inkscape:groupmode="layer" id="layer1" style="fill:#e30613">
    <path id="logo" d="m 10,50 c 0,-22 18,-40 40,-40 22,0 40,18 40,40 0,22 -18,40 -40,40 C 28,90 10,72 10,50.00001"/>
    <path id="dot" d="m 90,10 h 5 v 5 h -5 z"/>
  </g>
''')
ink("cut_and_construction", 100, 60, f'''  <g inkscape:groupmode="layer" id="cut">
    <path id="outline" {CUT} d="M 10,10 H 90 V 50 H 10 Z"/>
    <path id="centre" {CUT} d="M 50,5 V 55"/>
    <path id="mark" {CUT} d="m 20,20 l 5,5 l 5,-5"/>
  </g>
''')
ink("circle_as_arcs", 40, 40, '''  <path sodipodi:type="arc" style="fill:#000" id="path4" sodipodi:cx="20" sodipodi:cy="20" sodipodi:rx="15" sodipodi:ry="15"
     d="M 35,20 A 15,15 0 0 1 20,35 15,15 0 0 1 5,20 15,15 0 0 1 20,5 15,15 0 0 1 35,20 Z"/>
''')
ink("rounded_rects", 100, 100, '''  <g inkscape:groupmode="layer" id="layer1">
    <rect style="fill:#cccccc;stroke:none" id="r1" width="80" height="50" x="10" y="10" rx="12" ry="6"/>
    <rect style="fill:#ffffff;stroke:none" id="r2" width="20" height="20" x="20" y="20" rx="10"/>
  </g>
''')
g = gear(50, 50, 40, 32, 12)
ink("gear_evenodd", 100, 100, f'''  <path id="gear" style="fill:#000;fill-rule:evenodd"
     d="M {pts(g[:1])} L {pts(g[1:])} Z M 58,50 A 8,8 0 0 0 42,50 A 8,8 0 0 0 58,50 Z"/>
''')
ink("compact_numbers", 40, 40, '''  <path id="compact" style="fill:#000" d="M5 5h30v30H5zm5 5v20h20V10z"/>
  <path id="compact2" style="fill:#333" d="M36.5.5l3 0 0 3-3 0z"/>
''')
ink("nested_transforms", 100, 100, '''  <g inkscape:groupmode="layer" id="layer1" transform="translate(50,50)">
    <g transform="rotate(30)">
      <g transform="translate(-20,-10)">
        <rect id="turned" style="fill:#000" width="40" height="20"/>
      </g>
    </g>
  </g>
''')
ink("hidden_layer", 100, 100, '''  <g inkscape:groupmode="layer" id="layer2" style="display:none" inkscape:label="Guides">
    <rect width="100" height="100" style="fill:#00f"/>
  </g>
  <g inkscape:groupmode="layer" id="layer1">
    <path style="fill:#000" d="M 10 10 L 60 10 L 10 50 Z"/>
  </g>
''')

AI_HEAD = '''<?xml version="1.0" encoding="utf-8"?>
<!-- Generator: Adobe Illustrator 27.0.0, SVG Export Plug-In . SVG Version: 6.00 Build 0)  -->
<svg version="1.1" id="Layer_1" xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" x="0px" y="0px"
\t viewBox="0 0 {w} {h}" style="enable-background:new 0 0 {w} {h};" xml:space="preserve">
<style type="text/css">
{css}
</style>
'''

def ai(name, w, h, css, body):
    files[f"illustrator_{name}.svg"] = AI_HEAD.format(w=w, h=h, css=css) + body + "</svg>\n"

ai("polygon_classes", 200, 200, "\t.st0{fill:#231F20;}\n\t.st1{fill:#FFFFFF;}",
   f'<polygon class="st0" points="{pts([(100,10),(190,80),(160,190),(40,190),(10,80)])}"/>\n'
   f'<polygon class="st1" points="{pts([(100,60),(130,120),(70,120)])}"/>\n')
ai("cut_lines_cdata", 100, 100, "<![CDATA[\n\t.cls-1{fill:none;stroke:#231f20;stroke-miterlimit:10;}\n\t.cls-2{fill:#0a0a0a;}\n]]>",
   '<polyline class="cls-1" points="5,5 95,5 95,95"/>\n<circle class="cls-2" cx="50" cy="50" r="30"/>\n')
ai("ellipse_rotated", 100, 100, "\t.st0{fill:#000000;}",
   '<ellipse transform="matrix(0.7071 -0.7071 0.7071 0.7071 -20.7107 50)" class="st0" cx="50" cy="50" rx="40" ry="15"/>\n')
ai("rect_rotate", 100, 100, "\t.st0{fill:#3C3C3B;}",
   '<rect x="30" y="30" transform="matrix(0.7071 0.7071 -0.7071 0.7071 50 -20.7107)" class="st0" width="40" height="40"/>\n')
ai("compound_path", 120, 120, "\t.st0{fill-rule:evenodd;clip-rule:evenodd;fill:#1D1D1B;}",
   '<path class="st0" d="M10,10h100v100H10V10z M30,30v20h20V30H30z M70,70v20h20V70H70z"/>\n')
ai("filled_polyline", 100, 100, "\t.st0{fill:#E30613;stroke:#000000;}",
   '<polyline class="st0" points="10,90 50,10 90,90 "/>\n')
ai("circles_in_rect", 200, 100, "\t.st0{fill:#FFFFFF;stroke:#000000;stroke-width:0.5;}\n\t.st1{fill:none;stroke:#000000;stroke-width:0.5;}",
   '<rect x="0.5" y="0.5" class="st0" width="199" height="99"/>\n<circle class="st1" cx="50" cy="50" r="20"/>\n'
   '<circle class="st1" cx="150" cy="50" r="20"/>\n<ellipse class="st1" cx="100" cy="50" rx="8" ry="30"/>\n')
ai("entities_doctype", 100, 100, "\t.st0{fill:#000;}", '<path class="st0" d="M10,10C40,0,60,0,90,10C100,40,100,60,90,90C60,100,40,100,10,90C0,60,0,40,10,10z"/>\n')
files["illustrator_entities_doctype.svg"] = files["illustrator_entities_doctype.svg"].replace(
    '<?xml version="1.0" encoding="utf-8"?>',
    '<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd" [\n\t<!ENTITY ns_svg "http://www.w3.org/2000/svg">\n]>')
ai("style_attrs_mixed", 100, 100, "\t.st0{fill:#000;}",
   '<g style="fill:none;stroke:#000"><path d="M 10 10 L 90 10 L 90 90 L 10 90 Z"/><path class="st0" d="M 40 40 L 60 40 L 50 60 Z"/></g>\n')

# Font outlines: quadratic curves (TrueType), holes as counter-wound contours.
def quad_ring(cx, cy, rx, ry, n, rev=False):
    # n on-curve points on an ellipse with off-curve control points where tangents meet.
    on = [(cx + rx * math.cos(2 * math.pi * k / n), cy + ry * math.sin(2 * math.pi * k / n)) for k in range(n)]
    c = 1 / math.cos(math.pi / n)
    off = [(cx + rx * c * math.cos(2 * math.pi * (k + 0.5) / n), cy + ry * c * math.sin(2 * math.pi * (k + 0.5) / n)) for k in range(n)]
    if rev:
        on = on[::-1]; off = off[::-1]
        off = off[-1:] + off[:-1]
        on = [on[-1]] + on[:-1]
        # rebuild: for reversed, control between on[k] and on[k+1]
        seq = [(cx + rx * math.cos(-2 * math.pi * k / n), cy + ry * math.sin(-2 * math.pi * k / n)) for k in range(n)]
        offs = [(cx + rx * c * math.cos(-2 * math.pi * (k + 0.5) / n), cy + ry * c * math.sin(-2 * math.pi * (k + 0.5) / n)) for k in range(n)]
        on, off = seq, offs
    d = f"M{fmt(on[0][0])} {fmt(on[0][1])}"
    for k in range(n):
        p = off[k]; q = on[(k + 1) % n]
        d += f"Q{fmt(p[0])} {fmt(p[1])} {fmt(q[0])} {fmt(q[1])}"
    return d

def glyph(name, d, extra="", transform=None):
    t = f' transform="{transform}"' if transform else ""
    files[f"glyph_{name}.svg"] = (f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1000 1000">\n'
                                 f'  <path id="glyph"{t} d="{d}"{extra}/>\n</svg>\n')

glyph("O", quad_ring(500, 500, 400, 450, 8) + "Z" + quad_ring(500, 500, 250, 320, 8, rev=True) + "Z")
glyph("A_no_z", "M100 900L450 100L550 100L900 900L750 900L680 720L320 720L250 900L100 900M400 600L600 600L500 350L400 600")
glyph("smooth_T", "M200 500Q200 200 500 200T800 500T500 800T200 500Z")
glyph("B_two_counters", "M150 100H550Q800 100 800 300Q800 450 650 480Q850 520 850 700Q850 900 550 900H150Z"
      "M300 230V430H520Q640 430 640 330Q640 230 520 230Z M300 560V770H550Q690 770 690 665Q690 560 550 560Z")
glyph("evenodd_attr", quad_ring(500, 500, 450, 450, 12) + "Z" + quad_ring(500, 500, 300, 300, 12) + "Z", ' fill-rule="evenodd"')
glyph("font_units_flipped", "M100 100L900 100L900 300L600 300L600 900L400 900L400 300L100 300Z", "", "matrix(1 0 0 -1 0 1000)")
glyph("o_no_z_gap", quad_ring(500, 500, 400, 400, 8)[:-3] + "499")  # the last point 1 unit short of the start

def icon(name, body, view="0 0 24 24", attrs=""):
    files[f"icon_{name}.svg"] = f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{view}"{attrs}>{body}</svg>\n'

icon("material_bbox", '<path d="M0 0h24v24H0z" fill="none"/><path d="M12 2C6.48 2 2 6.48 2 12s4.48 10 10 10 10-4.48 10-10S17.52 2 12 2zm1 15h-2v-2h2v2zm0-4h-2V7h2v6z"/>', attrs=' width="24" height="24"')
icon("feather_strokes", '<circle cx="12" cy="12" r="10"/><line x1="12" y1="8" x2="12" y2="12"/><line x1="12" y1="16" x2="12.01" y2="16"/>',
     attrs=' width="24" height="24" fill="none" stroke="currentColor" stroke-width="2" stroke-linecap="round" stroke-linejoin="round"')
grid = "".join(f"M{5+6*i} {5+6*j}h3v3h-3z" for i in range(3) for j in range(3))
icon("grid_subpaths", f'<path fill="currentColor" fill-rule="evenodd" d="M2 2h20v20H2z{grid}"/>')
icon("heart_arcs", '<path d="M12 21.35l-1.45-1.32C5.4 15.36 2 12.28 2 8.5 2 5.42 4.42 3 7.5 3c1.74 0 3.41.81 4.5 2.09C13.09 3.81 14.76 3 16.5 3 19.58 3 22 5.42 22 8.5c0 3.78-3.4 6.86-8.55 11.54L12 21.35z"/>')
icon("ring_evenodd", '<path fill-rule="evenodd" d="M12 2a10 10 0 1 0 0 20a10 10 0 1 0 0-20zm0 4a6 6 0 1 1 0 12a6 6 0 1 1 0-12z"/>')
icon("simple_icons_no_z", '<title>Brand</title><path d="M2 2h20v20H2V2.0001M6 6v12h12V6H6"/>')
icon("bootstrap_16", '<path d="M8 0a8 8 0 1 1 0 16A8 8 0 0 1 8 0zM4.5 7.5a.5.5 0 0 0 0 1h7a.5.5 0 0 0 0-1h-7z"/>', view="0 0 16 16", attrs=' width="16" height="16" fill="currentColor"')
icon("compact_arc_flags", '<path d="M4 12a8 8 0 1016 0 8 8 0 10-16 0z"/>')

def tf(name, body, view="0 0 100 100"):
    files[f"transform_{name}.svg"] = f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{view}">{body}</svg>\n'

tf("matrix_shear", '<rect transform="matrix(1 0 0.5 1 10 10)" width="40" height="30"/>')
tf("rotate_about", '<rect x="30" y="40" width="40" height="20" transform="rotate(45 50 50)"/>')
tf("scale_circle", '<circle cx="0" cy="0" r="10" transform="translate(50 50) scale(3 1.5)"/>')
tf("skew_x", '<rect x="20" y="20" width="30" height="30" transform="skewX(20)"/>')
tf("skew_y", '<ellipse cx="40" cy="30" rx="20" ry="10" transform="skewY(-15)"/>')
tf("chain", '<g transform="translate(10,20) rotate(15)"><path transform="scale(2,1.5)" d="M0 0h20v10a5 5 0 0 1-5 5H0z"/></g>')
tf("mirror", '<path transform="scale(-1 1) translate(-100 0)" d="M10 50a40 40 0 0 1 80 0z"/>')

def cad(name, body, w=200, h=100):
    files[f"cad_{name}.svg"] = (f'<?xml version="1.0" standalone="no"?>\n<svg xmlns="http://www.w3.org/2000/svg" width="{w}mm" height="{h}mm" viewBox="0 0 {w} {h}">\n'
                                f'<g fill="none" stroke="black" stroke-width="0.1">\n{body}</g>\n</svg>\n')

cad("gap_rounding", '<path d="M 10.000000 10.000000 L 190.000000 10.000000 L 190.000000 90.000000 A 20.000000 20.000000 0 0 1 170.000000 110.000000 L 10.000000 90.000000 L 10.000012 10.000004"/>\n', h=120)
cad("gap_too_big", '<path id="panel" d="M 10 10 H 190 V 90 H 10 Z"/>\n<path id="flap" d="M 20 20 H 60 V 60 H 20 V 20.3"/>\n')
cad("per_entity_paths", '<path d="M 10 10 H 190 V 90 H 10 Z"/>\n<circle cx="100" cy="50" r="20"/>\n<line x1="0" y1="50" x2="200" y2="50"/>\n')

def bad(name, text):
    files[f"refused_{name}.svg"] = text

bad("viewport_unit", '<svg xmlns="http://www.w3.org/2000/svg"><rect id="r" x="10vw" width="10" height="10"/></svg>\n')
bad("only_open", '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><g fill="none" stroke="#000"><path id="a" d="M1 1 L9 1 L9 9"/><line id="b" x1="0" y1="5" x2="10" y2="5"/></g></svg>\n')
bad("nested_svg", '<svg xmlns="http://www.w3.org/2000/svg"><svg id="inner" viewBox="0 0 1 1"><rect width="1" height="1"/></svg></svg>\n')
g2 = gear(0, 0, 20, 12, 6)
bad("guide_across_gear", f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="-30 -30 60 60"><path id="gear" d="M {pts(g2)} Z"/>'
    '<circle id="guide" r="16" fill="none" stroke="#ccc"/></svg>\n')
bad("negative_rx", '<svg xmlns="http://www.w3.org/2000/svg"><rect id="r" width="10" height="10" rx="-1"/></svg>\n')

for name, text in sorted(files.items()):
    with open(os.path.join(HERE, name), "w") as f:
        f.write(text)
print(len(files), "files")
