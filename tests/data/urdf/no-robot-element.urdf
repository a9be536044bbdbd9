<?xml version="1.0"?>
<machine name="x"/>
