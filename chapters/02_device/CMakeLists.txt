# Chapter 02: the concept's library target (this folder's files) and the chapter program.
vkt_add_module(device CHAPTER 02 SOURCES device.cpp device_scoring.cpp DEPS instance)
vkt_add_chapter(02_device MODULES device)
