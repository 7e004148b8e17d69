<?xml version="1.0" encoding="UTF-8"?>
<robot id="1" name="malformed_assembly_doubling">
  <cuboid id="2" size="1 1 1"/>
  <assembly id="3" ref="2 2"/>
  <assembly id="4" ref="3 3"/>
  <assembly id="5" ref="4 4"/>
  <assembly id="6" ref="5 5"/>
  <assembly id="7" ref="6 6"/>
  <assembly id="8" ref="7 7"/>
  <assembly id="9" ref="8 8"/>
  <assembly id="10" ref="9 9"/>
  <assembly id="11" ref="10 10"/>
  <assembly id="12" ref="11 11"/>
  <assembly id="13" ref="12 12"/>
  <assembly id="14" ref="13 13"/>
  <assembly id="15" ref="14 14"/>
  <assembly id="16" ref="15 15"/>
  <assembly id="17" ref="16 16"/>
  <assembly id="18" ref="17 17"/>
  <assembly id="19" ref="18 18"/>
  <assembly id="20" ref="19 19"/>
  <assembly id="21" ref="20 20"/>
  <assembly id="22" ref="21 21"/>
  <assembly id="23" ref="22 22"/>
  <assembly id="24" ref="23 23"/>
  <assembly id="25" ref="24 24"/>
  <assembly id="26" ref="25 25"/>
  <assembly id="27" ref="26 26"/>
  <assembly id="28" ref="27 27"/>
  <assembly id="29" ref="28 28"/>
  <assembly id="30" ref="29 29"/>
  <assembly id="31" ref="30 30"/>
  <assembly id="32" ref="31 31"/>
  <render ref="32"/>
</robot>
