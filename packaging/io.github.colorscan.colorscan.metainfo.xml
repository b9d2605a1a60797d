<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.colorscan.colorscan</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>colorscan</name>
  <summary>Color 3D laser scanning workstation</summary>
  <description>
    <p>
      colorscan drives a line laser turned by a stepper motor and a color camera to scan
      objects in 3D with their colors: it calibrates the camera and every laser plane,
      triangulates the laser line into points, colors each point from the color picture, and
      merges the frames of several positions of the object into one colored model.
    </p>
    <p>
      Without hardware it runs on a simulated rig. Models are exported as PLY, OBJ, STL, XYZ or
      CSV for MeshLab, CloudCompare, Blender and slicers.
    </p>
  </description>
  <launchable type="desktop-id">colorscan.desktop</launchable>
  <provides>
    <binary>colorscan</binary>
    <binary>colorscan-cli</binary>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>Engineering</category>
  </categories>
  <releases>
    <release version="0.1.0" date="2026-12-12"/>
  </releases>
  <content_rating type="oars-1.1"/>
</component>
