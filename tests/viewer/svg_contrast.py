#!/usr/bin/env python3
"""WCAG 2 contrast of every text of SVG pictures and charts, computed from the colours the files
actually use: each <text>'s fill (inherited through its groups, attributes or style) against the
colour of the topmost opaque shape drawn before it under its anchor point (rect, polygon, circle,
straight-edged path; translations and nested <svg> viewports followed), else the picture's
background. The anchor is the text's position, raised by a third of its font size (the middle of
lower-case glyphs), so this is a point sample, not the glyphs' whole extent.

usage: svg_contrast.py MIN_RATIO FILE.svg...   (exit 0: every text has at least MIN_RATIO, else 1)
Standard library only."""

import re
import sys
import xml.etree.ElementTree as ET

NAMED = {"white": (255, 255, 255), "black": (0, 0, 0), "red": (255, 0, 0), "gray": (128, 128, 128),
         "grey": (128, 128, 128)}


def colour(text):
    """(r, g, b) of '#rgb', '#rrggbb', 'rgb(r, g, b)' or a few names; None for 'none' or unknown."""
    if text is None:
        return None
    t = text.strip().lower()
    if re.fullmatch(r"#[0-9a-f]{6}", t):
        return tuple(int(t[i:i + 2], 16) for i in (1, 3, 5))
    if re.fullmatch(r"#[0-9a-f]{3}", t):
        return tuple(17 * int(c, 16) for c in t[1:])
    m = re.fullmatch(r"rgb\(\s*(\d+)\s*,\s*(\d+)\s*,\s*(\d+)\s*\)", t)
    if m:
        return tuple(int(v) for v in m.groups())
    return NAMED.get(t)


def luminance(rgb):
    def linear(v):
        v /= 255.0
        return v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4
    r, g, b = (linear(v) for v in rgb)
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def contrast(a, b):
    la, lb = luminance(a), luminance(b)
    return (max(la, lb) + 0.05) / (min(la, lb) + 0.05)


def local(tag):
    return tag.rsplit("}", 1)[-1]


def attribute(el, name):
    """A presentation attribute or the same property in style=""."""
    style = el.get("style", "")
    m = re.search(r"(?:^|;)\s*" + re.escape(name) + r"\s*:\s*([^;]+)", style)
    return m.group(1).strip() if m else el.get(name)


def number(text, default=0.0):
    m = re.match(r"\s*(-?[\d.]+(?:e-?\d+)?)", text or "")
    return float(m.group(1)) if m else default


def translate(el):
    m = re.search(r"translate\(\s*(-?[\d.e]+)[\s,]+(-?[\d.e]+)?", el.get("transform", ""))
    return (float(m.group(1)), float(m.group(2) or 0.0)) if m else (0.0, 0.0)


def inside(point, polygon):
    x, y = point
    hit = False
    for (x1, y1), (x2, y2) in zip(polygon, polygon[1:] + polygon[:1]):
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            hit = not hit
    return hit


def path_polygon(d):
    """The vertices of a path of M/L/H/V/Z commands (absolute or relative); None for curves."""
    if re.search(r"[CcSsQqTtAa]", d):
        return None
    points, x, y = [], 0.0, 0.0
    tokens = re.findall(r"[MmLlHhVvZz]|-?[\d.]+(?:e-?\d+)?", d)
    command, i = "M", 0
    while i < len(tokens):
        t = tokens[i]
        if t.isalpha():
            command, i = t, i + 1
            if command in "Zz":
                continue
            continue
        if command in "MLml":
            dx, dy = float(tokens[i]), float(tokens[i + 1])
            i += 2
            x, y = (x + dx, y + dy) if command.islower() else (dx, dy)
        elif command in "Hh":
            x = x + float(t) if command == "h" else float(t)
            i += 1
        elif command in "Vv":
            y = y + float(t) if command == "v" else float(t)
            i += 1
        else:
            i += 1
            continue
        points.append((x, y))
    return points if len(points) >= 3 else None


def check(path, minimum):
    root = ET.parse(path).getroot()
    shapes = []  # (contains(point), rgb), in drawing order
    texts = []  # (where, text, rgb, point, background candidates so far)
    background = colour("#ffffff")

    def walk(el, fill, opacity, ox, oy, scale):
        tag = local(el.tag)
        dx, dy = translate(el)
        ox, oy = ox + scale * dx, oy + scale * dy
        f = attribute(el, "fill")
        fill = f if f is not None else fill
        op = attribute(el, "opacity")
        opacity = opacity * (number(op, 1.0) if op else 1.0)
        fo = attribute(el, "fill-opacity")
        shape_opacity = opacity * (number(fo, 1.0) if fo else 1.0)
        if tag == "svg" and el is not root:
            vb = [float(v) for v in (el.get("viewBox") or "0 0 0 0").replace(",", " ").split()]
            s = scale
            if vb[2] > 0 and el.get("width"):
                s = scale * number(el.get("width")) / vb[2]
            ox, oy = ox + scale * number(el.get("x")) - s * vb[0], oy + scale * number(el.get("y")) - s * vb[1]
            scale = s
        rgb = colour(fill) if fill else colour("#000000")
        opaque = rgb is not None and shape_opacity >= 0.99
        at = lambda x, y: (ox + scale * x, oy + scale * y)
        if tag == "rect" and opaque:
            x0, y0 = at(number(el.get("x")), number(el.get("y")))
            x1, y1 = at(number(el.get("x")) + number(el.get("width")), number(el.get("y")) + number(el.get("height")))
            shapes.append((lambda p, a=(x0, y0, x1, y1): a[0] <= p[0] <= a[2] and a[1] <= p[1] <= a[3], rgb))
        elif tag in ("polygon", "path") and opaque:
            if tag == "polygon":
                v = [float(c) for c in re.findall(r"-?[\d.]+(?:e-?\d+)?", el.get("points", ""))]
                polygon = list(zip(v[0::2], v[1::2]))
            else:
                polygon = path_polygon(el.get("d", ""))
            if polygon and len(polygon) >= 3:
                polygon = [at(x, y) for x, y in polygon]
                shapes.append((lambda p, q=polygon: inside(p, q), rgb))
        elif tag == "circle" and opaque:
            cx, cy = at(number(el.get("cx")), number(el.get("cy")))
            r = scale * number(el.get("r"))
            shapes.append((lambda p, c=(cx, cy, r): (p[0] - c[0]) ** 2 + (p[1] - c[1]) ** 2 <= c[2] ** 2, rgb))
        elif tag == "text":
            content = "".join(el.itertext()).strip()
            size = number(attribute(el, "font-size") or "10", 10.0)
            if content and rgb is not None:
                point = at(number(el.get("x")), number(el.get("y")) - size / 3.0)
                under = next((c for contains, c in reversed(shapes) if contains(point)), background)
                texts.append((content, rgb, under))
            return
        for child in el:
            walk(child, fill, opacity, ox, oy, scale)

    walk(root, None, 1.0, 0.0, 0.0, 1.0)
    failures, worst = [], None
    for content, rgb, under in texts:
        ratio = contrast(rgb, under)
        if worst is None or ratio < worst[0]:
            worst = (ratio, content, rgb, under)
        if ratio < minimum:
            failures.append(f"{path}: text {content!r}: colour rgb{rgb} on rgb{under}: contrast {ratio:.2f} < {minimum}")
    return len(texts), worst, failures


def main():
    minimum = float(sys.argv[1])
    failures = []
    for path in sys.argv[2:]:
        count, worst, bad = check(path, minimum)
        failures += bad
        if worst:
            print(f"{path}: {count} texts, lowest contrast {worst[0]:.2f} ({worst[1]!r}, rgb{worst[2]} on rgb{worst[3]})")
        else:
            print(f"{path}: no text")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
