# flagged: chapter 02 links chapter 05
rt_chapter(NUMBER 02 NAME early SOURCES early.cpp DEPENDS rt_ch05)
