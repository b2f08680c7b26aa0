# Chapter 01: the concept's library target (this folder's files) and the chapter program.
vkt_add_module(instance CHAPTER 01 SOURCES check.cpp instance.cpp DEPS base)
vkt_add_chapter(01_instance MODULES instance)
