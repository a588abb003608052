<?xml version="1.0" encoding="utf-8"?>
<annotationlist>
<annotation>
  <image><name>train/img_3_a.png</name></image>
  <annorect><x1>10</x1><y1>103</y1><x2>60</x2><y2>203</y2><silhouette><id>3</id></silhouette></annorect>
</annotation>
<annotation>
  <image><name>train/img_3_b.png</name></image>
  <annorect><x1>200</x1><y1>50</y1><x2>240</x2><y2>150</y2></annorect>
  <annorect><x1>300.5</x1><y1>60</y1><x2>340.5</x2><y2>160</y2><silhouette><id>3</id></silhouette></annorect>
</annotation>
</annotationlist>
