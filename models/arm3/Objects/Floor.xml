<?xml version="1.0" encoding="UTF-8"?>
<object id="1797490000001" name="Floor">
  <cuboid id="1" name="floor" size="1.2 1.2 0.01"/>
  <assembly id="2" name="floor_place" ref="1">
    <translate xyz="0 0 -0.005"/>
  </assembly>
  <render ref="2" color="0.85 0.87 0.9"/>
</object>
