vkt_add_chapter(01_instance SOURCES 01_instance/main.cpp MODULES base instance)
vkt_add_chapter(02_device SOURCES 02_device/main.cpp MODULES base instance device)
vkt_add_chapter(03_swapchain SOURCES 03_swapchain/main.cpp MODULES base instance device swapchain)
vkt_add_chapter(04_render_pass SOURCES 04_render_pass/main.cpp MODULES base instance device swapchain render_pass)
