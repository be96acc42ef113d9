<?xml version="1.0" encoding="UTF-8"?>
<!-- The JVM build of the Kaitai Struct compiler, pinned (tools/parsers/build.py runs it).
     It generates the Java and Go parsers (the npm build cannot name a Go package) and the
     read-write Python and Java code (the npm build has no read-write mode). -->
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <groupId>motn-kaitai.tools</groupId>
  <artifactId>ksc-jvm</artifactId>
  <version>1</version>
  <packaging>pom</packaging>
  <dependencies>
    <dependency>
      <groupId>io.kaitai</groupId>
      <artifactId>kaitai-struct-compiler_2.13</artifactId>
      <version>0.11</version>
    </dependency>
  </dependencies>
  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <version>3.6.1</version>
      </plugin>
    </plugins>
  </build>
</project>
