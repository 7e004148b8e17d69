<?xml version="1.0" encoding="UTF-8"?>
<robot id="1" name="malformed_triangle_budget">
  <sphere id="2" radius="1" resolution="1000"/>
  <sphere id="3" radius="1" resolution="1000"/>
  <sphere id="4" radius="1" resolution="1000"/>
  <sphere id="5" radius="1" resolution="1000"/>
  <sphere id="6" radius="1" resolution="1000"/>
  <render ref="2"/>
  <render ref="3"/>
  <render ref="4"/>
  <render ref="5"/>
  <render ref="6"/>
</robot>
