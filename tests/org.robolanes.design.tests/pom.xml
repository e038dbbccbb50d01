<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.robolanes</groupId>
    <artifactId>org.robolanes.parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
    <relativePath>../../pom.xml</relativePath>
  </parent>
  <artifactId>org.robolanes.design.tests</artifactId>
  <!-- A fragment of org.robolanes.design: the tests reach its package-private seams, and its class
       loader (the one the activator looks Sirius up with) sees the stand-in registries here. -->
  <packaging>eclipse-test-plugin</packaging>

  <build>
    <plugins>
      <plugin>
        <groupId>org.eclipse.tycho</groupId>
        <artifactId>tycho-surefire-plugin</artifactId>
        <configuration>
          <!-- The tests read the shipped examples. -->
          <argLine>-Drobolanes.root=${maven.multiModuleProjectDirectory}</argLine>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
