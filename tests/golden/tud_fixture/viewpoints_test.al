<?xml version="1.0" encoding="utf-8"?>
<annotationlist>
<annotation>
  <image><name>test/t1.png</name></image>
  <annorect><x1>100</x1><y1>20</y1><x2>150</x2><y2>220</y2><silhouette><id>1</id></silhouette></annorect>
  <annorect><x1>300</x1><y1>40</y1><x2>350</x2><y2>240</y2><silhouette><id>5</id></silhouette></annorect>
</annotation>
<annotation>
  <image><name>test/t2.png</name></image>
  <annorect><x1>20</x1><y1>30</y1><x2>60</x2><y2>130</y2><silhouette><id>3</id></silhouette></annorect>
</annotation>
</annotationlist>
