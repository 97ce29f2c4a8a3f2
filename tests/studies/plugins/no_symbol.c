/* A shared library that is not an odeval plugin: it exports no odeval_plugin. */
int not_an_odeval_plugin(void);
int not_an_odeval_plugin(void) { return 0; }
