cfddem_module(cfddem_document SOURCES html_writer.cpp markdown_writer.cpp base64.cpp DEPS cfddem_core fmt::fmt)
