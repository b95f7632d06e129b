#!/usr/bin/env python3
"""Writes the test robot "UT-mu2 as published": models/ut-mu2/ut-mu2.urdf with what a ROS
description carries (README, "URDF"): a <visual> on every link, collision meshes on some links,
package:// names some of which resolve (binary and ASCII STL, OBJ) and some not (absent files, an
absent package, .dae), a plain relative name, <material>, <transmission> and <gazebo> tags.

The collision meshes lie inside the link's own collision box, so they add geometry that touches
nothing the box does not: the robot's physics is the shipped URDF's. The trunk carries a red
visual-only "head" above it, which only the renderer shows.

Run from the repository root: python3 tests/data/published-urdf/make_published_urdf.py
(the outputs are committed; the tests never run this)."""
import os
import re
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
PACKAGE = os.path.join(HERE, "packages", "ut_mu2_description")


def cube_triangles():
    v = [(-0.5, -0.5, -0.5), (0.5, -0.5, -0.5), (0.5, 0.5, -0.5), (-0.5, 0.5, -0.5),
         (-0.5, -0.5, 0.5), (0.5, -0.5, 0.5), (0.5, 0.5, 0.5), (-0.5, 0.5, 0.5)]
    faces = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
             (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
    return [tuple(v[i] for i in f) for f in faces]


def write_binary_stl(path, triangles):
    with open(path, "wb") as f:
        f.write(b"pedilab test mesh".ljust(80, b"\0"))
        f.write(struct.pack("<I", len(triangles)))
        for t in triangles:
            f.write(struct.pack("<3f", 0.0, 0.0, 0.0))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")


def write_ascii_stl(path, triangles):
    with open(path, "w") as f:
        f.write("solid cube\n")
        for t in triangles:
            f.write("  facet normal 0 0 0\n    outer loop\n")
            for p in t:
                f.write("      vertex %g %g %g\n" % p)
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid cube\n")


def write_meshes():
    os.makedirs(os.path.join(PACKAGE, "meshes"), exist_ok=True)
    os.makedirs(os.path.join(HERE, "meshes"), exist_ok=True)
    with open(os.path.join(PACKAGE, "package.xml"), "w") as f:
        f.write('<?xml version="1.0"?>\n<package format="2">\n  <name>ut_mu2_description</name>\n'
                '  <version>0.0.0</version>\n  <description>pedilab test data</description>\n'
                '  <maintainer email="none@example.com">none</maintainer>\n  <license>MIT</license>\n</package>\n')
    write_binary_stl(os.path.join(PACKAGE, "meshes", "box.stl"), cube_triangles())
    write_ascii_stl(os.path.join(PACKAGE, "meshes", "box_ascii.stl"), cube_triangles())
    write_binary_stl(os.path.join(HERE, "meshes", "arm.stl"), cube_triangles())
    # A triangular prism (convex), within the unit cube.
    with open(os.path.join(PACKAGE, "meshes", "wedge.obj"), "w") as f:
        f.write("# a triangular prism\n")
        for x in (-0.5, 0.5):
            f.write("v %g -0.5 -0.5\nv %g 0.5 -0.5\nv %g 0 0.5\n" % (x, x, x))
        f.write("f 1 3 2\nf 4 5 6\nf 1 2 5\nf 1 5 4\nf 2 3 6\nf 2 6 5\nf 3 1 4\nf 3 4 6\n")
    # An octahedron: the head.
    with open(os.path.join(PACKAGE, "meshes", "head.obj"), "w") as f:
        f.write("# an octahedron\nv 0.5 0 0\nv -0.5 0 0\nv 0 0.5 0\nv 0 -0.5 0\nv 0 0 0.5\nv 0 0 -0.5\n")
        f.write("f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n")


def scaled(size, factor):
    return " ".join("%g" % (factor * float(s)) for s in size.split())


# Collision meshes added to a link (inside its first box: the box's size times the factor), and
# collision meshes that are dropped (a note each). The feet's meshes are replaced by the soles.
PKG = "package://ut_mu2_description/meshes/"
ADDED = {
    "left_hip_abduction": (PKG + "box.stl", 0.8),
    "right_hip_abduction": (PKG + "box.stl", 0.8),
    "left_knee_flexion": (PKG + "wedge.obj", 0.8),
    "right_knee_flexion": (PKG + "box_ascii.stl", 0.8),
    "left_shoulder_abduction": ("meshes/arm.stl", 0.8),
}
DROPPED = {
    "left_elbow_flexion": [PKG + "forearm.dae"],
    "right_elbow_flexion": [PKG + "absent_forearm.stl"],
    "right_shoulder_abduction": ["package://ut_mu2_meshes/upperarm.stl"],
    "left_hand": [PKG + "hand.dae", PKG + "absent_hand.stl"],
    "left_foot": [PKG + "foot.stl"],
    "right_foot": [PKG + "box.stl"],
}
# Visuals of the links without collision boxes: names that do not resolve (not drawn).
UNRESOLVED_VISUALS = {
    "left_elbow_rotation": PKG + "visual/elbow.dae",
    "right_elbow_rotation": PKG + "visual/elbow.dae",
    "left_hip_flexion": PKG + "visual/absent_hip.stl",
    "right_hip_flexion": "package://ut_mu2_meshes/hip.stl",
    "left_knee_rotation": PKG + "visual/knee.dae",
    "right_knee_rotation": PKG + "visual/knee.dae",
    "left_ankle_flexion": PKG + "visual/absent_ankle.stl",
    "right_ankle_flexion": PKG + "visual/absent_ankle.stl",
}
COLOURS = {"blue": "0.16 0.36 0.72 1", "white": "0.9 0.9 0.88 1", "black": "0.18 0.18 0.2 1"}


def material_of(name):
    for colour in COLOURS:
        if name.endswith("_" + colour):
            return colour
    return None


def link_additions(link, body):
    boxes = re.findall(r'<collision name="([^"]*)">\s*<origin xyz="([^"]*)" rpy="([^"]*)"/>\s*'
                       r'<geometry><box size="([^"]*)"/></geometry>', body)
    out = []
    if boxes:
        name, xyz, rpy, size = boxes[0]
        colour = material_of(name)
        material = ('<material name="%s"/>' % colour if colour
                    else '<material name="%s_grey"><color rgba="0.62 0.64 0.68 1"/></material>' % link)
        out.append('    <visual name="%s_visual">\n      <origin xyz="%s" rpy="%s"/>\n      <geometry><mesh '
                   'filename="%sbox.stl" scale="%s"/></geometry>\n      %s\n    </visual>'
                   % (link, xyz, rpy, PKG, size, material))
    elif link in UNRESOLVED_VISUALS:
        out.append('    <visual>\n      <geometry><mesh filename="%s"/></geometry>\n      <material name="black"/>\n'
                   '    </visual>' % UNRESOLVED_VISUALS[link])
    else:
        raise SystemExit("link %s: no visual planned" % link)
    if link == "body":
        out.append('    <visual name="head">\n      <origin xyz="-0.03 0 0.25" rpy="0 0 0"/>\n      <geometry><mesh '
                   'filename="%shead.obj" scale="0.12 0.12 0.12"/></geometry>\n      <material name="red"/>\n'
                   '    </visual>' % PKG)
    if link in ADDED:
        uri, factor = ADDED[link]
        _, xyz, rpy, size = boxes[0]
        out.append('    <collision name="%s_mesh">\n      <origin xyz="%s" rpy="%s"/>\n      <geometry><mesh '
                   'filename="%s" scale="%s"/></geometry>\n    </collision>' % (link, xyz, rpy, uri, scaled(size, factor)))
    for uri in DROPPED.get(link, []):
        out.append('    <collision>\n      <geometry><mesh filename="%s" scale="0.001 0.001 0.001"/></geometry>\n'
                   '    </collision>' % uri)
    return out


def main():
    write_meshes()
    text = open(os.path.join(ROOT, "models", "ut-mu2", "ut-mu2.urdf")).read()
    text = re.sub(r"<!--.*?-->\n", "", text, flags=re.S)  # its header names the generator of the shipped file

    def add_to_link(m):
        link, body = m.group(1), m.group(2)
        return '<link name="%s">%s%s\n  </link>' % (link, body.rstrip(), "\n" + "\n".join(link_additions(link, body)))

    text = re.sub(r'<link name="([^"]*)">(.*?)\n  </link>', add_to_link, text, flags=re.S)
    materials = "".join('  <material name="%s"><color rgba="%s"/></material>\n' % (n, c) for n, c in COLOURS.items())
    materials += '  <material name="red"><color rgba="0.85 0.1 0.1 1"/></material>\n'
    header = ('<?xml version="1.0"?>\n<!-- UT-mu2 as a published ROS description would carry it: a pedilab test robot, '
              'written by make_published_urdf.py from models/ut-mu2/ut-mu2.urdf (MIT licence, see '
              'models/ut-mu2/LICENSE). -->\n')
    text = text.replace('<?xml version="1.0"?>\n', header, 1)
    text = text.replace('<robot name="ut-mu2">\n', '<robot name="ut-mu2">\n' + materials, 1)
    extras = []
    for joint in ("left_knee_flexion", "right_knee_flexion"):
        extras.append('  <transmission name="%s_transmission">\n    <type>transmission_interface/SimpleTransmission</type>\n'
                      '    <joint name="%s"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>\n'
                      '    <actuator name="%s_motor"><mechanicalReduction>100</mechanicalReduction></actuator>\n'
                      '  </transmission>\n' % (joint, joint, joint))
    extras.append('  <gazebo reference="left_foot">\n    <mu1>0.9</mu1>\n    <mu2>0.9</mu2>\n    <material>Gazebo/Black</material>\n'
                  '  </gazebo>\n')
    extras.append('  <gazebo>\n    <plugin name="ros_control" filename="libgazebo_ros_control.so">\n'
                  '      <robotNamespace>/ut_mu2</robotNamespace>\n    </plugin>\n  </gazebo>\n')
    text = text.replace("</robot>\n", "".join(extras) + "</robot>\n")
    with open(os.path.join(HERE, "ut-mu2-published.urdf"), "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
