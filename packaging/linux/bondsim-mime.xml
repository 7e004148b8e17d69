<?xml version="1.0" encoding="UTF-8"?>
<!-- The file types of BondSim, for shared-mime-info (installed as share/mime/packages/bondsim.xml).
     Each type is known by its file name (scene files end in the generic .xml), by its root
     element (root-XML) and by the root element's text near the start (magic), which the
     content sniffers of GIO and Qt read. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-bondsim-model">
    <comment>BondSim bond-graph model</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.bgm"/>
    <root-XML namespaceURI="" localName="bondgraph"/>
    <magic priority="60">
      <match type="string" value="&lt;bondgraph " offset="0:256"/>
    </magic>
    <icon name="bondsim"/>
  </mime-type>
  <mime-type type="application/x-bondsim-component">
    <comment>BondSim library component</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.bgc"/>
    <root-XML namespaceURI="" localName="component-definition"/>
    <magic priority="60">
      <match type="string" value="&lt;component-definition " offset="0:256"/>
    </magic>
    <icon name="bondsim"/>
  </mime-type>
  <mime-type type="application/x-bondsim-scene+xml">
    <comment>BondSim 3D scene (project, robot or object)</comment>
    <sub-class-of type="application/xml"/>
    <root-XML namespaceURI="" localName="project"/>
    <root-XML namespaceURI="" localName="robot"/>
    <root-XML namespaceURI="" localName="object"/>
    <magic priority="60">
      <match type="string" value="&lt;project " offset="0:256"/>
      <match type="string" value="&lt;robot " offset="0:256"/>
      <match type="string" value="&lt;object " offset="0:256"/>
    </magic>
    <icon name="bondsim3d"/>
  </mime-type>
</mime-info>
