<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata for software centres. The first <release> must match project(VERSION) in the
     top-level CMakeLists.txt (packaging/CMakeLists.txt checks it). -->
<component type="desktop-application">
  <id>io.github.lookbench.Lookbench</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>Lookbench</name>
  <summary>Author PBR materials and preview them under HDRI lighting</summary>
  <description>
    <p>
      Lookbench is a look-development tool for physically based materials. It shows a material's
      base colour, normal, ORM and height maps on a sphere, a ground plane or a glTF model, lit by an
      HDRI environment through GPU-baked image-based lighting and an optional point light.
    </p>
    <ul>
      <li>Split-sum image-based lighting: diffuse irradiance, GGX-prefiltered specular and a BRDF table</li>
      <li>Exposure, tonemapping and OpenColorIO display transforms</li>
      <li>Materials saved as plain JSON files</li>
      <li>A headless command line (bake, render) that runs on Mesa's software OpenGL with no display</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.lookbench.Lookbench.desktop</launchable>
  <url type="homepage">https://github.com/lookbench/lookbench</url>
  <developer_name>Lookbench developers</developer_name>
  <categories>
    <category>Graphics</category>
    <category>3DGraphics</category>
  </categories>
  <keywords>
    <keyword>PBR</keyword>
    <keyword>material</keyword>
    <keyword>HDRI</keyword>
    <keyword>glTF</keyword>
  </keywords>
  <provides>
    <binary>lookbench</binary>
  </provides>
  <requires>
    <display_length compare="ge">768</display_length>
  </requires>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release: the editor, the IBL bake and the headless command line.</p>
      </description>
    </release>
  </releases>
</component>
