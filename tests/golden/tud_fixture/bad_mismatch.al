<annotationlist>
<annotation>
  <image><name>train/x.png</name></image>
  <annorect><x1>0</x1><y1>0</y1><x2>40</x2><y2>100</y2><silhouette><id>4</id></silhouette></annorect>
</annotation>
</annotationlist>
