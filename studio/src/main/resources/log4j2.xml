<?xml version="1.0" encoding="UTF-8"?>
<!-- The studio's server (GLSP, Jetty) logs only warnings and errors, to standard error. -->
<Configuration status="WARN">
  <Appenders>
    <Console name="stderr" target="SYSTEM_ERR">
      <PatternLayout pattern="robolanes studio: %level %c{1}: %m%n"/>
    </Console>
  </Appenders>
  <Loggers>
    <Root level="warn"><AppenderRef ref="stderr"/></Root>
  </Loggers>
</Configuration>
