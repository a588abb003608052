<?xml version="1.0" encoding="utf-8"?>
<annotationlist>
<annotation>
  <image><name>validate/v1.png</name></image>
  <annorect><x1>0</x1><y1>0</y1><x2>40</x2><y2>100</y2><silhouette><id>7</id></silhouette></annorect>
</annotation>
</annotationlist>
