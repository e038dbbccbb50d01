<?xml version="1.0" encoding="UTF-8"?>
<!-- Benchmarks (bench/validate and friends): programs that print figures, not tests. -->
<project xmlns="http://maven.apache.org/POM/4.0.0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.robolanes</groupId>
    <artifactId>org.robolanes.parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <artifactId>org.robolanes.bench</artifactId>
  <packaging>jar</packaging>

  <dependencies>
    <dependency>
      <!-- Run against the shaded tool, cli/target/robolanes.jar (see bench/build.sh). -->
      <groupId>org.robolanes</groupId><artifactId>org.robolanes.cli</artifactId><version>${project.version}</version>
      <scope>provided</scope>
    </dependency>
  </dependencies>

  <build>
    <!-- bench/build.sh puts it on the class path after the tool's jar. -->
    <finalName>robolanes-bench</finalName>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration><release>21</release></configuration>
      </plugin>
    </plugins>
  </build>
</project>
