# Physics libraries shared by several plugins' engines. Pure C++: no framework includes.
add_subdirectory(contact)
