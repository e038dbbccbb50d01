<?xml version="1.0" encoding="UTF-8"?>
<!-- The p2 update site, self-contained: target/repository holds the RoboLanes features and every
     bundle they need, so an Eclipse installs from it without any other site. -->
<project xmlns="http://maven.apache.org/POM/4.0.0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.robolanes</groupId>
    <artifactId>org.robolanes.parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <artifactId>org.robolanes.updatesite</artifactId>
  <packaging>eclipse-repository</packaging>

  <build>
    <plugins>
      <plugin>
        <groupId>org.eclipse.tycho</groupId>
        <artifactId>tycho-p2-repository-plugin</artifactId>
        <version>${tycho.version}</version>
        <configuration>
          <includeAllDependencies>true</includeAllDependencies>
          <repositoryName>RoboLanes</repositoryName>
        </configuration>
      </plugin>
      <!-- The repository must hold exactly the pinned bundle set: a version floating in from a
           Central POM range, or a bundle silently dropped, fails the build. -->
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <executions>
          <execution>
            <id>check-bundle-set</id>
            <phase>verify</phase>
            <goals><goal>exec</goal></goals>
            <configuration>
              <executable>bash</executable>
              <arguments>
                <argument>${maven.multiModuleProjectDirectory}/releng/check-bundles.sh</argument>
                <argument>${project.build.directory}/repository</argument>
                <argument>${maven.multiModuleProjectDirectory}/releng/expected-bundles.txt</argument>
              </arguments>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
