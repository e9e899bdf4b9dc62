-- a file named for nothing that fails before returning
error("no train here\27[31m\r")
