<?xml version="1.0" encoding="UTF-8"?>
<!-- The file types of BondSim, for shared-mime-info (installed as share/mime/packages/bondsim.xml) -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-bondsim-model">
    <comment>BondSim bond-graph model</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.bgm"/>
    <root-XML namespaceURI="" localName="bondgraph"/>
    <icon name="bondsim"/>
  </mime-type>
  <mime-type type="application/x-bondsim-component">
    <comment>BondSim library component</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.bgc"/>
    <root-XML namespaceURI="" localName="component-definition"/>
    <icon name="bondsim"/>
  </mime-type>
  <mime-type type="application/x-bondsim-scene+xml">
    <comment>BondSim 3D scene (project, robot or object)</comment>
    <sub-class-of type="application/xml"/>
    <root-XML namespaceURI="" localName="project"/>
    <root-XML namespaceURI="" localName="robot"/>
    <root-XML namespaceURI="" localName="object"/>
    <icon name="bondsim3d"/>
  </mime-type>
</mime-info>
