<?xml version="1.0" encoding="UTF-8"?>
<project id="7301002" name="MotorBench">
  <robot name="Motor"/>
</project>
